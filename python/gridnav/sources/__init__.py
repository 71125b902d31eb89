"""Sources: the core's objects built from a configuration. Worlds (rectangles on a grid today; an
image or a map file next) and scans (simulated by a beam fan today; replayed from a log next), the
scans as an iterator of batches."""
