"""`python -m chatbot.evaluate --json`: the clarification policies against the simulated user (kept at this public module path; the code is `chatbot.evaluation.evaluate`)."""

import sys

from chatbot.evaluation.evaluate import main

if __name__ == "__main__":
    sys.exit(main())
