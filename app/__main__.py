"""`python -m app`: the same as the `lighting-lab` command."""

from app.cli import main

raise SystemExit(main())
