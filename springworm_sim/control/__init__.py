"""Controllers: the gaits (``gaits``: the registry; ``phases``: what they are made of), the
state machine that runs them (``state``, ``machine``, ``seek``; ``controller`` drives it as a
rollout's controller) and the remote-control command stream (``remote``)."""
