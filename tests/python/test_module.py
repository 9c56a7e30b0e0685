"""The module's constants, version, parameter table and error type."""

import math

import pytest

import sandwater as sw


def test_version_matches_the_library():
    assert isinstance(sw.version, str)
    major, minor, patch = (int(part) for part in sw.version.split("."))
    assert sw.version_info == (major, minor, patch)
    assert sw.__version__ == sw.version


def test_phase_constants_are_the_c_values():
    assert (sw.FLUID, sw.SAND) == (1, 2)


def test_flag_constants_are_distinct_bits():
    flags = [sw.FLAG_PARTICLE_CAPACITY, sw.FLAG_EMITTER_SATURATED, sw.FLAG_SPEED_CLAMPED,
             sw.FLAG_CONTACT_CAPACITY, sw.FLAG_CROWDED_CELL, sw.FLAG_NON_FINITE]
    assert all(f > 0 and f & (f - 1) == 0 for f in flags)
    assert len(set(flags)) == 6
    assert sw.FLAG_CROWDED_CELL == 16 and "FLAG_CROWDED_CELL" in sw.__all__
    assert sw.FLAG_NON_FINITE == 32 and "FLAG_NON_FINITE" in sw.__all__


def test_passes_are_named_in_order():
    assert sw.PASSES == ("emit", "build_grid", "density", "forces", "absorb", "spread", "integrate", "compact")


PAPER_NAMES = ["k_s", "k_d", "k_t", "k_r", "k_p", "k_bridge", "w_threshold", "w_max", "w_f", "w_fluid",
               "mu", "rho0", "k", "p_g"]


def test_param_table_has_every_paper_name_with_unit_and_range():
    info = sw.param_info()
    for name in PAPER_NAMES:
        assert name in info, name
    for name, row in info.items():
        assert isinstance(row["unit"], str) and row["unit"], name
        assert isinstance(row["description"], str) and row["description"], name
        assert row["min"] <= row["max"], name


def test_default_params_lie_in_range_and_scale_with_radius():
    info = sw.param_info()
    small, large = sw.default_params(0.01), sw.default_params(0.02)
    assert set(small) == set(info)
    for name, value in small.items():
        assert info[name]["min"] <= value <= info[name]["max"], (name, value)
    # Froude scaling: a stiffness scales with R^2, so twice the radius gives four times k_s.
    assert large["k_s"] == pytest.approx(4 * small["k_s"], rel=1e-5)
    assert sw.default_params() == small


def test_default_params_reject_a_string():
    with pytest.raises(TypeError):
        sw.default_params("big")


def test_error_is_a_value_error_with_a_code():
    assert issubclass(sw.Error, ValueError)
    with pytest.raises(sw.Error) as info:
        sw.World(particle_radius=-1.0)
    assert info.value.code == "SW_ERROR_OUT_OF_RANGE"
    assert info.value.result == -4
    assert "particleRadius" in str(info.value)


def test_derived_quantities_follow_the_documented_formulas(backend):
    with sw.World(backend=backend, particle_radius=0.02, max_particles=100) as w:
        p = w.params
        R = 0.02
        assert p["R"] == pytest.approx(R)
        assert p["h"] == pytest.approx(2 * R)
        assert p["grain_mass"] == pytest.approx(p["grain_density"] * 4 / 3 * math.pi * R**3, rel=1e-5)
        assert p["fluid_mass"] == pytest.approx(p["rho0"] * R**3, rel=1e-5)
        assert p["grain_volume"] > 0
