"""An independent truth checker for the instruction samples (issue 13); see checker.py."""
