"""Measuring the dialog: the simulated user, the policy evaluation, the benchmarks and the stress run.

    simuser.py   SimUser: answers clarifying questions as a person would, with noise
    evaluate.py  `python -m chatbot.evaluate`: the policies against the simulated user
    bench.py     `python -m chatbot.bench`: seconds from an instruction to the pick
    stress/      `python -m chatbot.stress`: fuzzing, malformed files, memory, replays

(`python -m chatbot.tui_bench`, the TUI's start-up timing, lives beside chatbot/tui/.)
"""

__all__: list[str] = []
