"""The subcommands, in the order ``springworm --help`` lists them (the CLI tests' one list)."""

COMMANDS = (
    "model",
    "validate",
    "rollout",
    "mission",
    "render",
    "bench",
    "optimize",
    "sweep",
    "soak",
    "params",
    "scenes",
    "gaits",
    "faults",
)
