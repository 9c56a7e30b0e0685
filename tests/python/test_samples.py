"""The Python sample scenes (samples/python) run: one frame each, checked by the samples' own health
checks (finite state, water conserved)."""

import importlib
import pathlib
import re
import sys

import pytest

SAMPLES = pathlib.Path(__file__).resolve().parents[2] / "samples" / "python"
SCENES = ["pile_of_sand", "wet_surface_sinks", "faucet_on_sand", "three_columns", "shovel", "water_on_sand_bed",
          "sandcastle"]
FRAME_LINE = r"\s*\d+\s+\d+\.\d{3}\s"


@pytest.fixture(scope="module", autouse=True)
def samples_on_path():
    sys.path.insert(0, str(SAMPLES))
    yield
    sys.path.remove(str(SAMPLES))


@pytest.mark.parametrize("scene", SCENES)
def test_scene_runs_and_conserves_water(scene, backend, capsys):
    module = importlib.import_module(scene)
    status = module.main(["--frames", "2", "--threads", "1", "--backend", backend])
    out = capsys.readouterr().out
    assert status == 0, out
    assert f"scene: {scene}" in out
    assert f"backend {backend}," in out  # it ran on the backend asked for
    assert ": conserved" in out
    frames = [line for line in out.splitlines() if re.match(FRAME_LINE, line)]
    assert len(frames) == 3, out  # frame 0 and two stepped frames


def test_sandcastle_wave_comes_after_standing(backend, capsys):
    module = importlib.import_module("sandcastle")
    status = module.main(["--frames", "3", "--stand", "0.03", "--threads", "1", "--backend", backend])
    out = capsys.readouterr().out
    assert status == 0, out
    assert "model static" in out  # the castle's model unless --model says otherwise
    lines = out.splitlines()
    wave = [i for i, line in enumerate(lines) if line.startswith("  wave: ")]
    assert len(wave) == 1, out
    before = [line for line in lines[:wave[0]] if re.match(FRAME_LINE, line)]
    after = [line for line in lines[wave[0]:] if re.match(FRAME_LINE, line)]
    assert len(before) == 3 and len(after) == 1, out  # frames 0-2 stand, the wave comes before frame 3
    assert int(after[0].split()[2]) > 0  # fluid particles in frame 3
    assert "before the wave" in out and ": conserved" in out


@pytest.mark.parametrize("model", ["paper", "static"])
def test_three_columns_runs_under_each_model(model, backend, capsys):
    module = importlib.import_module("three_columns")
    status = module.main(["--frames", "1", "--threads", "1", "--model", model, "--backend", backend])
    out = capsys.readouterr().out
    assert status == 0, out
    assert f"model {model}," in out
    assert f"columns (model {model})" in out
    finals = [line for line in out.splitlines() if re.match(r"\s+(dry|wet|overwet)\s+w ", line)]
    assert len(finals) == 3, out


@pytest.mark.parametrize("args", [["--dt", "5"], ["--model", "nonsense"]])
def test_bad_options_are_refused(args, capsys):
    module = importlib.import_module("faucet_on_sand")
    with pytest.raises(SystemExit) as exit_info:
        module.main(args)
    assert exit_info.value.code == 2
