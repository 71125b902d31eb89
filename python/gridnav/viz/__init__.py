"""Pictures: functions that draw on a matplotlib Axes or build a Figure, never plt.show()."""
