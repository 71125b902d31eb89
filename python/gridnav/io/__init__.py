"""Files: atomic writes, the files a mapping or planning run writes, and the readers of the formats
the field uses (the core's MovingAI reader today)."""
