# python -m gridnav: the console script's entry, so that a stop while the commands import is one line too.
from gridnav_entry import main

raise SystemExit(main())
