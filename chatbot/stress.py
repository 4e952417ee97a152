"""`python -m chatbot.stress --json`: the reliability run (kept at this public module path; the code is `chatbot.evaluation.stress.__main__`)."""

import sys

from chatbot.evaluation.stress.__main__ import main

if __name__ == "__main__":
    sys.exit(main())
