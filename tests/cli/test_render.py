"""``springworm render`` gives a lit picture with the worm in it, for every scene."""

import dataclasses

import imageio.v3 as iio
import mujoco
import pytest

from springworm_sim.cli import main
from springworm_sim.cli.render import scene_view
from springworm_sim.params import Params
from springworm_sim.runner.snapshot import light_up, settled
from springworm_sim.scenes import SCENES, build_scene
from springworm_sim.sim.render import tracking_camera, use_offscreen_gl
from springworm_sim.sim.simulation import worm_geoms

SETTLE = 0.2  # s: enough to set the worm down; the default view frames it all the same


@pytest.mark.parametrize("name", list(SCENES))
def test_every_scene_is_lit_and_the_worm_fills_part_of_the_picture(name):
    """What ``snapshot`` renders (settled, lit, the scene's view), with a segmentation image
    beside it: bright and varied enough to see, the worm's geoms on at least 1 % of it."""
    params = Params()
    model = build_scene(name, params).spec.compile()
    data = settled(model, params, SETTLE, name)
    light_up(model)
    camera = tracking_camera(model, data, **dataclasses.asdict(scene_view(name)))
    use_offscreen_gl()
    with mujoco.Renderer(model, height=120, width=160) as renderer:
        renderer.update_scene(data, camera=camera)
        image = renderer.render().astype(float)
        renderer.enable_segmentation_rendering()
        renderer.update_scene(data, camera=camera)
        ids, types = renderer.render().transpose(2, 0, 1)
    assert image.mean() >= 20 and image.std() >= 8, (image.mean(), image.std())
    worm = worm_geoms(model)
    on_worm = (types == mujoco.mjtObj.mjOBJ_GEOM) & (ids >= 0) & worm[ids.clip(0)]
    assert on_worm.mean() >= 0.01, on_worm.mean()


def test_the_dark_reactor_head_is_lit_unless_dark_is_asked_for(tmp_path):
    """The rpv head has no light of its own: the picture adds one; ``--dark`` leaves it dark."""
    brightness = {}
    for extra in ([], ["--dark"]):
        out = tmp_path / f"rpv{len(extra)}.png"
        args = ["render", "--scene", "rpv", "--width", "64", "--height", "48", "--out", str(out)]
        assert main([*args, "--settle", str(SETTLE), *extra]) == 0
        brightness[bool(extra)] = iio.imread(out).astype(float).mean()
    assert brightness[False] >= 20 and brightness[True] < 20, brightness
