"""The UI layer: the window host, the command table, dialogs, and the views (one module each)."""
