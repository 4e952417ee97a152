"""`python -m chatbot.cli`: the robochat command line (kept at this public module path; the code is `chatbot.app.cli`)."""

import sys

from chatbot.app.cli import main

if __name__ == "__main__":
    sys.exit(main())
