"""Domain randomisation: each episode draws its variations within the stated ranges, from the
episode's seed (the same seed, the same robot), and a ranges file is read or refused in one
line; faults given to an environment are in every episode."""

import numpy as np
import pytest

from springworm_sim.params import ParamError
from springworm_sim.runner.env import SpringWormEnv
from springworm_sim.runner.gym_env import SpringWormGymEnv
from springworm_sim.runner.randomize import Ranges, load_ranges


def test_draws_stay_within_the_ranges_and_follow_the_seed():
    ranges = Ranges()
    draws = [ranges.draw(np.random.default_rng(s)) for s in range(200)]
    for name, (kind, key) in {
        "friction_scale": ("friction", "scale"),
        "magnet_scale": ("supply", "scale"),
        "mass_scale": ("mass", "scale"),
        "imu_noise_deg": ("imu-noise", "angle_deg"),
        "cable_slack": ("slack-cable", "length"),
    }.items():
        lo, hi = getattr(ranges, name)
        got = [f.number(key) for d in draws for f in d if f.kind == kind]
        assert lo <= min(got) and max(got) <= hi
        assert max(got) - min(got) > 0.8 * (hi - lo)  # the whole range is used
    assert ranges.draw(np.random.default_rng(7)) == ranges.draw(np.random.default_rng(7))


def test_an_environment_draws_a_new_robot_each_episode_and_the_same_for_a_seed():
    env = SpringWormEnv("flat", time_limit=0.05, seed=4, randomize=True, faults=["dead-magnet"])
    env.reset()
    first = env.episode_faults
    env.reset()
    second = env.episode_faults
    assert first[0].kind == "dead-magnet" and second[0].kind == "dead-magnet"
    assert first != second
    env.reset(seed=4)
    assert env.episode_faults == first


def test_the_gym_environment_reports_its_episodes_variations():
    env = SpringWormGymEnv("flat", time_limit=0.05, randomize=True)
    _, info = env.reset(seed=1)
    kinds = [spec.split(":")[0] for spec in info["faults"]]
    assert kinds == ["friction", "supply", "mass", "imu-noise", *["slack-cable"] * 4]
    _, _, _, _, info_after = env.step(np.zeros(6))
    assert info_after["faults"] == info["faults"]


def test_a_ranges_file_sets_some_ranges_and_keeps_the_rest(tmp_path):
    path = tmp_path / "ranges.toml"
    path.write_text("[randomize]\nfriction_scale = [0.9, 1.0]\n")
    ranges = load_ranges(path)
    assert ranges.friction_scale == (0.9, 1.0) and ranges.mass_scale == Ranges().mass_scale


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("[randomize]\nfriction = [0.9, 1.0]\n", "unknown range 'friction'"),
        ("[randomize]\nmass_scale = 1.0\n", "mass_scale must be [lo, hi], got 1.0"),
        ("[randomize]\nmass_scale = [1.2, 1.0]\n", "mass_scale: must be [lo, hi] with 0.5"),
        ("[randomize]\ncable_slack = [0, 0.5]\n", "cable_slack: must be [lo, hi] with 0 <= lo"),
        ("[randomize\n", "cannot read it"),
    ],
)
def test_bad_ranges_files_are_refused_in_one_line(tmp_path, text, message):
    path = tmp_path / "ranges.toml"
    path.write_text(text)
    with pytest.raises(ParamError) as err:
        load_ranges(path)
    assert message in str(err.value) and "\n" not in str(err.value)
