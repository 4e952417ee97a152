"""The conversation with the robot, headless except for chatbot/tui.

    dialog/       one utterance in, one Reply out: the stages read -> find -> ask -> act -> reply
    clarify/      asking which one: belief, the three policies, question wording, answer reading
    router.py     which grounder reads a phrase, and why; the grounder-mode names
    transcripts/  the transcript YAML format, recording, replay, saving
    app/          the command line, the console, slash commands, startup, the dialog process
    tui/          the Textual app (the only package that imports textual)
    evaluation/   the simulated user, the policy evaluation, the benchmarks, the stress run

Importing `chatbot` loads nothing else.
"""

__all__: list[str] = []  # the subpackages are the API
