"""The report (``gridnav report``): the assignment's questions answered from gridnav's own runs.

One module per section, each measuring what it states and returning the numbers, tables and
figures its template needs (``task1_data_structure`` ... ``beyond``); ``builder`` runs them in the
assignment's order and renders ``templates/`` into report.md; ``html_page`` turns that into one
self-contained report.html with the figures embedded.
"""

from gridnav.report.builder import build_report

__all__ = ["build_report"]
