"""Regression tests: one file per class of failure the stress run (python -m chatbot.stress) found."""
