"""``python -m executive.cli``: the ``saytree`` command."""

from executive.cli import main

raise SystemExit(main())
