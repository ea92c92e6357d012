"""The rpv scene: it compiles and steps, it is dark, its nozzles are where the layout says, and
its access hole is open."""

import mujoco
import numpy as np

from springworm_sim import names
from springworm_sim.scenes import build_scene
from springworm_sim.scenes.vessel import VesselLayout


def _check_nozzles_are_where_the_layout_says(model, layout: VesselLayout) -> None:
    """The nozzles, their welds and sites are where the layout says; the magnets ignore them."""
    assert len(layout.labels) == 37 and "3_3" in layout.labels  # the pole's nozzle
    for k, label in enumerate(layout.labels):
        nozzle = model.geom(f"nozzle_{label}")
        np.testing.assert_allclose(nozzle.pos[:2], layout.axes[k])
        assert nozzle.conaffinity[0] == names.INERT_CONAFFINITY
        weld = model.site(f"weld_{label}")
        np.testing.assert_allclose(weld.pos, layout.feet[k])
        ring = model.geom(f"weld_{label}_0")
        assert ring.conaffinity[0] == names.INERT_CONAFFINITY
        np.testing.assert_allclose(
            np.hypot(*(ring.pos[:2] - layout.axes[k])), layout.weld_radius, rtol=0.05
        )


def _check_access_hole_is_open(model, data) -> None:
    """The access hole is open: a ray along its axis passes the wall, one above or beside it
    does not."""
    hole = model.site("access_hole")
    axis = hole.quat  # the site's z axis points through the hole, inwards
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, axis)
    inward = mat.reshape(3, 3)[:, 2]
    geomid = np.zeros(1, np.int32)
    walls = {k for k in range(model.ngeom) if model.geom(k).name.startswith(("wall_", "rim_"))}

    def first_hit(origin: np.ndarray) -> int:
        mujoco.mj_ray(model, data, origin, inward, None, 1, -1, geomid)
        return int(geomid[0])

    outside = hole.pos - 0.1 * inward
    assert first_hit(outside) not in walls
    assert first_hit(outside + np.array([0, 0, 0.065])) in walls
    assert first_hit(outside + 0.065 * np.cross(inward, [0, 0, 1.0])) in walls


def test_rpv_scene_compiles_steps_and_is_dark(params):
    scene = build_scene("rpv", params)
    layout = scene.vessel
    model = scene.spec.compile()
    data = mujoco.MjData(model)
    magnets = [
        model.actuator(names.magnet_actuator(c, j)).id
        for c in names.CLAWS
        for j in range(names.MAGNETS_PER_CLAW)
    ]
    data.ctrl[magnets] = 1.0
    for _ in range(int(0.2 / model.opt.timestep)):
        mujoco.mj_step(model, data)
    assert all(w.number == 0 for w in data.warning)
    # Darkness: the head lamp is the only light, the headlight is off, no sky.
    assert [model.light(i).name for i in range(model.nlight)] == [names.HEAD_LAMP]
    assert not model.vis.headlight.diffuse.any() and not model.vis.headlight.ambient.any()
    assert model.ntex == 1  # the steel texture only
    _check_nozzles_are_where_the_layout_says(model, layout)
    assert model.geom("head").conaffinity[0] == names.STEEL_CONAFFINITY
    # The worm lies at the start, heading up: its claws straddle the start point.
    mid = (data.site(names.TAIL_ORIGIN).xpos + data.site(names.HEAD_ORIGIN).xpos) / 2
    foot = mid / np.linalg.norm(mid) * layout.head_radius
    assert np.linalg.norm(foot - layout.start) < 0.01
    _check_access_hole_is_open(model, data)


def test_the_worm_fits_the_hole_over_the_deck(params):
    """With the fixture in place, the deck is the hole's sill: a 65 mm wide, 74 mm tall worm
    lying on it, centred, clears the rim by under 2 mm all round; 3 mm off centre it does not."""
    scene = build_scene("rpv:entry=1", params)
    port = scene.vessel.port
    model = scene.spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    rim = {k for k in range(model.ngeom) if model.geom(k).name.startswith("rim_")}
    across = np.cross([0.0, 0.0, 1.0], port.inward)
    outside = port.at(port.wall_outer + 0.05)
    geomid = np.zeros(1, np.int32)

    def hits_rim(side: float, height: float) -> bool:
        origin = outside + side * across + [0.0, 0.0, height]
        mujoco.mj_ray(model, data, origin, port.inward, None, 1, -1, geomid)
        return int(geomid[0]) in rim

    corners = [(s * w, h) for s in (-1, 1) for w, h in ((0.0325, 0.001), (0.0325, 0.074))]
    assert not any(hits_rim(w, h) for w, h in corners)
    assert all(hits_rim(w + s * 0.003, h) for s in (-1, 1) for w, h in corners if w * s > 0)
    # The worm starts on the launch plate outside, heading in along the hole's axis.
    mid = (data.site(names.TAIL_ORIGIN).xpos + data.site(names.HEAD_ORIGIN).xpos) / 2
    assert np.linalg.norm(mid[:2]) > port.wall_outer + 0.1
    heading = data.site(names.HEAD_ORIGIN).xpos - data.site(names.TAIL_ORIGIN).xpos
    assert heading @ port.inward > 0.99 * np.linalg.norm(heading)
    assert model.geom("deck").conaffinity[0] & names.FERRO_BIT
