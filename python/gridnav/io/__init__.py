"""The files of a run: what a command writes into its ``--out`` folder (the folder itself, the
figures, plan.json, a sweep's tables and logs), from the results of ``pipelines`` and the figures of
``viz``. The file formats these files are written in live below, in ``gridnav.formats``."""
