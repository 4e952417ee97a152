"""`python -m chatbot.tasks --json`: generated multi-step episodes (kept at this public module path; the code is `chatbot.evaluation.tasks`)."""

import sys

from chatbot.evaluation.tasks import main

if __name__ == "__main__":
    sys.exit(main())
