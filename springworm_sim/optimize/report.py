"""A search's outputs: ``best.toml`` (the parameters with a ``[gait]`` table),
``best.history.json`` (every generation's best and mean, and its candidates) and ``best.png``
(convergence), written together: all three or none."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

from springworm_sim.optimize.search import Candidate, Evaluator, Search
from springworm_sim.outputs import write_json, write_together
from springworm_sim.params import params_toml


def companions(best: Path) -> tuple[Path, Path]:
    """The history JSON and the plot beside ``best.toml``."""
    return best.with_name(f"{best.stem}.history.json"), best.with_suffix(".png")


def _scores(gen: list[Candidate]) -> list[float]:
    return [c.score for c in gen if c.score is not None]


def history(search: Search, evaluate: Evaluator) -> dict[str, Any]:
    """The search as JSON: its setup, the start, each generation (best, mean, candidates), and
    the best candidate."""
    generations = []
    for i, gen in enumerate(search.generations):
        scores = _scores(gen)
        top = min(gen, key=lambda c: c.cost)
        generations.append(
            {
                "generation": i,
                "best": top.score,
                "mean": sum(scores) / len(scores) if scores else None,
                "candidates": [dataclasses.asdict(c) for c in gen],
            }
        )
    return {
        "scenario": evaluate.scenario.name,
        "goal": dataclasses.asdict(search.goal),
        "duration_s": evaluate.duration,
        "seeds": list(range(evaluate.seed, evaluate.seed + evaluate.seeds)),
        "space": [dataclasses.asdict(d) for d in evaluate.space.dims],
        "start": dataclasses.asdict(search.start),
        "generations": generations,
        "best": dataclasses.asdict(search.best),
    }


def plot(search: Search, path: Path) -> None:
    """Convergence: each generation's best and mean figure, the start, and the threshold's
    centre where it has one."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    goal = search.goal
    fig, ax = plt.subplots(figsize=(6, 4))
    gens = range(len(search.generations))
    best = [min(g, key=lambda c: c.cost).score for g in search.generations]
    mean = [sum(s) / len(s) if (s := _scores(g)) else None for g in search.generations]
    ax.plot(gens, [float("nan") if b is None else b for b in best], "o-", label="generation best")
    ax.plot(gens, [float("nan") if m is None else m for m in mean], "s--", label="generation mean")
    if search.start.score is not None:
        ax.axhline(search.start.score, color="grey", ls=":", label="start")
    if goal.target is not None:
        ax.axhline(goal.target, color="green", ls="-.", label="threshold centre")
    ax.set_xlabel("generation")
    ax.set_xticks(list(gens))
    ax.set_ylabel(goal.metric)
    ax.set_title(f"CMA-ES ({goal.sense}): best {search.best.gait}", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, format="png", dpi=100)
    plt.close(fig)


def write_outputs(search: Search, evaluate: Evaluator, best: Path) -> None:
    """``best.toml`` (loadable with ``--params``, its ``[gait]`` the best gait), the history and
    the plot: all of them or none."""
    history_path, png = companions(best)
    params = evaluate.space.params(search.best.x, evaluate.base)
    text = params_toml(params, search.best.gait)
    write_together(
        [
            (best, lambda tmp: _write_text(tmp, text)),
            (history_path, lambda tmp: write_json(tmp, history(search, evaluate))),
            (png, lambda tmp: plot(search, tmp)),
        ]
    )


def _write_text(path: Path, text: str) -> None:
    path.write_text(text)
