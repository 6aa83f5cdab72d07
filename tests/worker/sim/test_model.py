"""The MjSpec-built model against spec sections 1.2-1.4."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from worker.sim import constants as C
from worker.sim import model as M
from worker.sim import terrain


def _name(m: mujoco.MjModel, obj: mujoco.mjtObj, i: int) -> str:
    return mujoco.mj_id2name(m, obj, i) or ""


def test_legacy_mass_is_reference_weight() -> None:
    m = M.build_model()
    assert M.robot_mass(m) == pytest.approx(C.LEGACY_ROBOT_MASS_SCALED, abs=1e-4)


def test_modern_mass_option() -> None:
    m = M.build_model(M.ModelConfig(legacy_capsule_mass=False))
    assert M.robot_mass(m) == pytest.approx(9.1088, abs=1e-3)


def test_mass_scaling_scales_markers_too_and_keeps_stale_constants() -> None:
    plain = M.build_spec(M.ModelConfig()).compile()
    heavy = M.build_model(M.ModelConfig(legacy_capsule_mass=False))
    goal = mujoco.mj_name2id(heavy, mujoco.mjtObj.mjOBJ_BODY, C.GOAL_BODY)
    assert heavy.body_mass[goal] == pytest.approx(10 * plain.body_mass[goal])
    np.testing.assert_allclose(heavy.body_inertia, 10 * plain.body_inertia, rtol=1e-12)
    # Stale derived constants (no mj_setConst), as the reference.
    np.testing.assert_array_equal(heavy.dof_invweight0, plain.dof_invweight0)
    fresh = M.build_model(M.ModelConfig(legacy_capsule_mass=False, stale_invweight=False))
    assert not np.allclose(fresh.dof_invweight0, plain.dof_invweight0)


def test_legacy_inertia_axes() -> None:
    m = M.build_model()
    b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, C.LEG_LOWER_BODIES["FL"])
    assert sorted(m.body_inertia[b] / 10) == pytest.approx([2.0772e-4, 2.3590e-3, 2.3590e-3])


def test_floor_is_height_field() -> None:
    m = M.build_model()
    floor = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, C.FLOOR_GEOM)
    assert m.geom_type[floor] == mujoco.mjtGeom.mjGEOM_HFIELD
    assert m.geom_conaffinity[floor] == 1
    assert m.hfield_nrow[0] == 400 and m.hfield_ncol[0] == 4000
    assert m.hfield_size[0][:2] == pytest.approx([400.0, 40.0])
    assert m.hfield_size[0][3] == pytest.approx(0.1)
    assert m.hfield_size[0][2] == pytest.approx(terrain.ELEVATION_Z)
    assert m.opt.integrator == mujoco.mjtIntegrator.mjINT_RK4
    assert m.opt.timestep == pytest.approx(0.01)
    goal = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, C.GOAL_GEOM)
    assert m.geom_type[goal] == mujoco.mjtGeom.mjGEOM_CYLINDER
    assert m.geom_conaffinity[goal] == 0


def test_maze_model() -> None:
    m = M.build_model(M.ModelConfig(maze=True))
    walls = [i for i in range(m.ngeom)
             if _name(m, mujoco.mjtObj.mjOBJ_GEOM, i).startswith(C.WALL_GEOM_PREFIX)]
    assert len(walls) == 17
    centres = {(round(float(m.geom_pos[i][0]), 3), round(float(m.geom_pos[i][1]), 3))
               for i in walls}
    expected = {(x, 3.0) for x in (-3.0, 0.0, 3.0, 6.0, 9.0)} | {(9.0, 0.0)}
    expected |= {(x, -3.0) for x in (-3.0, 0.0, 3.0, 9.0)} | {(-3.0, -6.0), (9.0, -6.0)}
    expected |= {(x, -9.0) for x in (-3.0, 0.0, 3.0, 6.0, 9.0)}
    assert centres == expected
    for i in walls:
        assert m.geom_size[i] == pytest.approx([1.5, 1.5, 1.0])
        assert m.geom_pos[i][2] == pytest.approx(1.0)
    assert m.npair == 13 * 18
    assert all(m.pair_margin == 0)
    for name in (C.GOAL_BODY, *C.MAZE_MARKER_BODIES):
        assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name) >= 0


def test_constants_match_model() -> None:
    m = M.build_model()
    for k, joint in enumerate(C.JOINT_NAMES):
        j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, joint)
        assert m.jnt_qposadr[j] == C.HINGE_QPOS[k]
        assert m.jnt_dofadr[j] == C.HINGE_QVEL[k]
    for a, joint in enumerate(C.ACTUATOR_JOINTS):
        assert _name(m, mujoco.mjtObj.mjOBJ_JOINT, m.actuator_trnid[a][0]) == joint
        assert m.actuator_gear[a][0] == 150
    ctrl = np.arange(8.0)
    assert list(ctrl[list(C.ACTUATOR_TO_JOINT)]) == [2, 3, 4, 5, 6, 7, 0, 1]  # roll by -2
    assert list(ctrl[list(C.ACTUATOR_TO_JOINT)][list(C.JOINT_TO_ACTUATOR)]) == list(ctrl)


def test_observation_index_lists_match_spec() -> None:
    assert C.LEG_OBS == {
        "FL": (7, 8, 21, 22, 29, 30, 39, 40),
        "HL": (9, 10, 23, 24, 31, 32, 41, 42),
        "HR": (11, 12, 25, 26, 33, 34, 43, 44),
        "FR": (13, 14, 27, 28, 35, 36, 37, 38),
    }
    assert C.GLOBAL_OBS == (0, 1, 2, 3, 4, 5, 6, 15, 16, 17, 18, 19, 20, 45)
    assert (*range(7, 15), *range(21, 45)) == C.CENTRAL_LLC_OBS
    assert len(C.ALL_LEGS_OBS) == 32
