"""The reactor head's geometry: bad dimensions are refused, each naming its field."""

import pytest

from springworm_sim.params import ParamError
from springworm_sim.scenes import build_scene
from springworm_sim.scenes.vessel import RpvGeometry


def test_rpv_geometry_is_checked(params):
    with pytest.raises(ParamError, match=r"rpv.nozzle_rings: must be a whole number"):
        RpvGeometry(nozzle_rings=2.5)
    with pytest.raises(ParamError, match=r"rpv.nozzle_diameter: .* must be < nozzle_pitch"):
        build_scene("rpv:nozzle_pitch=0.1", params)
    with pytest.raises(ParamError, match=r"rpv.wall_radius: must be > "):
        RpvGeometry(wall_radius=0.9)
    with pytest.raises(ParamError, match=r"rpv.start_deg: the start must lie inside the wall"):
        RpvGeometry(start_deg=40.0)
