"""The Python sample scenes (samples/python) run: one frame each, checked by the samples' own health
checks (finite state, water conserved)."""

import importlib
import pathlib
import re
import sys

import pytest

SAMPLES = pathlib.Path(__file__).resolve().parents[2] / "samples" / "python"
SCENES = ["pile_of_sand", "wet_surface_sinks", "faucet_on_sand", "three_columns", "shovel", "water_on_sand_bed"]


@pytest.fixture(scope="module", autouse=True)
def samples_on_path():
    sys.path.insert(0, str(SAMPLES))
    yield
    sys.path.remove(str(SAMPLES))


@pytest.mark.parametrize("scene", SCENES)
def test_scene_runs_and_conserves_water(scene, capsys):
    module = importlib.import_module(scene)
    status = module.main(["--frames", "2", "--threads", "1"])
    out = capsys.readouterr().out
    assert status == 0, out
    assert f"scene: {scene}" in out
    assert ": conserved" in out
    frames = [line for line in out.splitlines() if re.match(r"\s*\d+\s+\d+\.\d{3}\s", line)]
    assert len(frames) == 3, out  # frame 0 and two stepped frames


def test_bad_options_are_refused(capsys):
    module = importlib.import_module("faucet_on_sand")
    with pytest.raises(SystemExit) as exit_info:
        module.main(["--dt", "5"])
    assert exit_info.value.code == 2
