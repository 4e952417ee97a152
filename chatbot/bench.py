"""`python -m chatbot.bench --json`: seconds from an instruction to the pick (kept at this public module path; the code is `chatbot.evaluation.bench`)."""

import sys

from chatbot.evaluation.bench import main

if __name__ == "__main__":
    sys.exit(main())
