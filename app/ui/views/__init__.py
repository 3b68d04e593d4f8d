"""The dockable views, one module each with `gui(...)`, and the registry the host docks them from."""
