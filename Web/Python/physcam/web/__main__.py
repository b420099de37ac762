"""python3 -m physcam.web: the ready app (app.py)."""
import sys

from .app import main

sys.exit(main())
