"""Robot and simulation parameters: frozen dataclasses in SI units, each value with its source.

Every field carries metadata (unit, allowed range, source and reason), so that validation, the
parameter table (docs/parameters.md) and the error messages all come from one place. A source is
one of:

- ``article``: a number the article gives;
- ``derived``: computed from article numbers with a stated formula;
- ``assumed``: the article is silent (its Table 1 is missing); chosen to fit the robot's size;
- ``calibrated``: an assumed value then fitted so the simulation reproduces an article figure.

Parameters load from TOML (``load_params``), take dotted overrides (``with_overrides``), and save
back to TOML (``save_params``). Any bad input raises ``ParamError`` whose message is one line that
names the field or file and what is allowed.

The groups live in ``body`` (backbone, cables), ``claws`` (claws, masses) and ``physics``
(contact, sim); ``core.Params`` holds them all; ``io`` reads and writes them.
"""

from springworm_sim.params.body import Backbone, Cables
from springworm_sim.params.claws import Claws, Masses
from springworm_sim.params.core import GROUPS, Params
from springworm_sim.params.fields import GRAVITY, ParamError, SimulationError, param
from springworm_sim.params.io import (
    describe,
    from_dict,
    load_gait,
    load_params,
    params_toml,
    parse_spec,
    save_params,
    to_dict,
    with_overrides,
)
from springworm_sim.params.options import Option, OptionValue
from springworm_sim.params.physics import Contact, Sim

__all__ = [
    "GRAVITY",
    "GROUPS",
    "Backbone",
    "Cables",
    "Claws",
    "Contact",
    "Masses",
    "Option",
    "OptionValue",
    "ParamError",
    "Params",
    "Sim",
    "SimulationError",
    "describe",
    "from_dict",
    "load_gait",
    "load_params",
    "param",
    "params_toml",
    "parse_spec",
    "save_params",
    "to_dict",
    "with_overrides",
]
