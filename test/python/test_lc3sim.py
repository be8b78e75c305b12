"""The Python module: kinematics, controllers bit for bit against the C++ loop, batches
with the GIL released, outputs as numpy arrays, replays and their bad-log errors."""
import os
import subprocess
import threading

import numpy as np
import pytest

import lc3sim

UR10_START = [0.0, -1.57, 1.57, -1.57, -1.57, 0.0]
# Every controller mode and each option away from its mode's default; the targets in world
# axes without rpy, so the reference is the start pose moved (docs/scenarios.md).
SCENARIO = """name: py_exact
sim: {duration: 0.4}
robots: [{name: ur10, model: ur10}]
controllers:
  - {name: lc3_robust, type: lc3, mode: robust}
  - {name: lc3_paper, type: lc3, mode: paper}
  - {name: dls, type: dls, nullspace_gain: 0.5, nullspace: exact}
  - {name: custom, type: lc3, mode: robust, objective: box, viability: false, k_max: 0.5,
     nullspace_weight: 2.0, velocity_source: filtered, velocity_filter_gain: 0.3}
chains:
  - name: arm
    base_link: base_link
    tip_link: tool0
    task: {gains: [2, 2, 2, 1, 1, 1], pseudo_inverse: svd, singular_threshold: 0.08}
    start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0], dq: [0.4, 0, -0.3, 0, 0, 0.2]}
    targets: [{position: [0.6, 0.3, 0.4], frame: world}]
"""
TASK = dict(gains=[2, 2, 2, 1, 1, 1], pseudo_inverse="svd", singular_threshold=0.08)
PYTHON_CONTROLLERS = {
    "lc3_robust": lambda limits: lc3sim.Lc3Controller(limits, "robust", **TASK),
    "lc3_paper": lambda limits: lc3sim.Lc3Controller(limits, "paper", **TASK),
    "dls": lambda limits: lc3sim.DlsController(limits, nullspace_gain=0.5, nullspace="exact", **TASK),
    "custom": lambda limits: lc3sim.Lc3Controller(
        limits, "robust", objective="box", viability=False, k_max=0.5, nullspace_weight=2.0,
        velocity_source="filtered", velocity_filter_gain=0.3, **TASK),
}


@pytest.fixture(scope="module")
def exact_batch(tmp_path_factory):
    folder = tmp_path_factory.mktemp("exact")
    scenario = folder / "py_exact.yaml"
    scenario.write_text(SCENARIO)
    result = lc3sim.run(scenario, folder / "out", jobs=2)
    assert result["failures"] == {}
    return folder


def test_chains_from_builtin_robots_and_urdf_files_agree(ur10, source_dir):
    assert ur10.dof == 6
    assert ur10.joint_names[0] == "shoulder_pan_joint"
    assert "ur10" in lc3sim.builtin_robots()
    robot = lc3sim.Robot(str(source_dir / "robots" / "ur10" / "ur10.urdf"))
    chain = robot.chain("base_link", "tool0")
    q = np.array(UR10_START)
    assert np.array_equal(chain.fk(q), ur10.fk(q))
    # the URDF's limits carry no acceleration; the limits file's do (5 rad/s²)
    assert np.all(np.isinf(chain.limits.ddq_max))
    assert np.all(ur10.limits.ddq_max == 5.0)
    # the repr shows every field, and why a controller would refuse these limits
    assert "ddq_max=[inf, inf, inf, inf, inf, inf]" in repr(chain.limits)
    assert "not usable by a controller: joint 0: acceleration limit" in repr(chain.limits)
    assert repr(ur10.limits).startswith("JointLimits(6 joints, q_min=[")
    assert "ddq_max=[5, 5, 5, 5, 5, 5]" in repr(ur10.limits) and "usable" not in repr(ur10.limits)
    with pytest.raises(lc3sim.InputError, match="no_such_link"):
        robot.chain("base_link", "no_such_link")


def test_a_chain_takes_a_moveit_limits_file_and_says_what_it_is(tmp_path):
    limits_file = tmp_path / "joint_limits.yaml"
    limits_file.write_text(
        "joint_limits:\n"
        "  shoulder_pan_joint: {has_acceleration_limits: true, max_acceleration: 2.5}\n"
        "  wrist_3_joint: {has_velocity_limits: true, max_velocity: 1.5,"
        " has_acceleration_limits: false, max_acceleration: 0}\n")
    chain = lc3sim.load_chain("ur10", "base_link", "tool0", limits_file=str(limits_file))
    # the file instead of limits.yaml, as a scenario's robots[i].limits_file: its
    # accelerations, and a false flag sets nothing (wrist_3 has none, not limits.yaml's 5)
    assert chain.limits.ddq_max[0] == 2.5 and chain.limits.ddq_min[0] == -2.5
    assert not np.isfinite(chain.limits.ddq_max[5]) and chain.limits.dq_max[5] == 1.5
    assert repr(chain) == ("Chain('base_link' -> 'tool0', 6 joints: shoulder_pan_joint, "
                           "shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, "
                           "wrist_3_joint)")
    limits_file.write_text("joint_limits:\n  elbow_joint: {has_acceleration_limits: true,"
                           " max_acceleration: -1}\n")
    with pytest.raises(lc3sim.InputError, match="joint_limits.yaml:2"):
        lc3sim.load_chain("ur10", "base_link", "tool0", limits_file=str(limits_file))


def test_the_jacobian_is_the_derivative_of_forward_kinematics(ur10):
    q = np.array([0.3, -1.2, 1.1, -0.4, 0.8, 0.2])
    J = ur10.jacobian(q)
    assert J.shape == (6, 6)
    h = 1e-6
    for i in range(6):
        dq = np.zeros(6)
        dq[i] = h
        plus, minus = ur10.fk(q + dq), ur10.fk(q - dq)
        velocity = (plus[:3, 3] - minus[:3, 3]) / (2 * h)
        dR = (plus[:3, :3] - minus[:3, :3]) / (2 * h) @ ur10.fk(q)[:3, :3].T
        omega = np.array([dR[2, 1], dR[0, 2], dR[1, 0]])
        assert np.allclose(J[:3, i], velocity, atol=1e-8)
        assert np.allclose(J[3:, i], omega, atol=1e-8)


@pytest.mark.parametrize("variant", sorted(PYTHON_CONTROLLERS))
def test_a_python_step_equals_the_cpp_step_bit_for_bit(exact_batch, ur10, variant):
    trace = lc3sim.load_trace(exact_batch / "out" / f"py_exact-{variant}")
    controller = PYTHON_CONTROLLERS[variant](ur10.limits)
    q_log, dq_log = trace.joints("arm", "q"), trace.joints("arm", "dq")
    commanded = trace.joints("arm", "dq_cmd")
    status = trace["arm.status"]
    controller.set_current_command(dq_log[0])  # the start velocity, as the run's motors hold it
    X_BR = ur10.fk(q_log[0])  # X_WB = I; the target keeps the start orientation
    X_BR[:3, 3] = [0.6, 0.3, 0.4]
    for k in range(len(trace.t)):
        command, step_status = controller.step(q_log[k], dq_log[k], ur10.jacobian(q_log[k]),
                                               ur10.fk(q_log[k]), X_BR)
        assert command.tobytes() == commanded[k].tobytes(), f"step {k}"
        assert step_status == status[k]
    assert controller.counters["steps"] == len(trace.t)
    metrics = lc3sim.load_metrics(exact_batch / "out" / f"py_exact-{variant}")
    assert metrics["chains"]["arm"]["mode"] == controller.mode


def test_controller_options_are_checked(ur10):
    with pytest.raises(TypeError, match="unknown option 'gain'"):
        lc3sim.Lc3Controller(ur10.limits, gain=2.0)
    with pytest.raises(ValueError, match="velocity_source: expected one of measured, commanded, filtered"):
        lc3sim.Lc3Controller(ur10.limits, velocity_source="predicted")
    with pytest.raises(ValueError, match="mode"):
        lc3sim.Lc3Controller(ur10.limits, mode="fast")
    with pytest.raises(ValueError, match="acceleration limit must be finite"):
        lc3sim.Lc3Controller(lc3sim.Robot(ur10_urdf()).chain("base_link", "tool0").limits)
    assert lc3sim.Lc3Controller(ur10.limits, "paper").mode == "paper"
    assert lc3sim.Lc3Controller(ur10.limits, "paper", recovery=True).mode == "custom"
    controller = lc3sim.DlsController(ur10.limits)
    with pytest.raises(ValueError, match="expected q and dq of 6"):
        controller.step(np.zeros(5), np.zeros(6), np.zeros((6, 6)), np.eye(4), np.eye(4))


def test_step_names_the_argument_of_a_wrong_shape(ur10):
    q = np.array([0.3, -1.2, 1.5, -1.9, -1.4, 0.2])
    J, X = ur10.jacobian(q), ur10.fk(q)
    controller = lc3sim.Lc3Controller(ur10.limits)
    bad_calls = {
        "J of 6 × 6, got 6, 6 and 5 × 6": lambda: controller.step(q, q, J[:5], X, X),
        "X_BE: expected a 4 × 4 homogeneous transform, got 3 × 4": lambda: controller.step(q, q, J, X[:3], X),
        r"X_BR: the last row of a homogeneous transform must be \[0 0 0 1\]": lambda: controller.step(q, q, J, X, 2 * X),
        "V_ff: expected 6 values, got 3": lambda: controller.step(q, q, J, X, X, V_ff=np.zeros(3)),
        "set_current_command: dq: expected 6 values, got 2": lambda: controller.set_current_command(np.zeros(2)),
    }
    for message, call in bad_calls.items():
        with pytest.raises(ValueError, match=message):
            call()
    assert controller.counters["steps"] == 0  # no bad call reached Step()
    # a row vector and a plain list are vectors too, and step as the 1-D arrays do
    row, _ = lc3sim.Lc3Controller(ur10.limits).step(q.reshape(1, 6), list(q), J, X, X, V_ff=[0.0] * 6)
    flat, _ = lc3sim.Lc3Controller(ur10.limits).step(q, q, J, X, X)
    assert row.tobytes() == flat.tobytes()


def test_a_position_task_ignores_the_target_orientation(ur10):
    q = np.array([0.3, -1.2, 1.5, -1.9, -1.4, 0.2])
    dq = np.full(6, 0.1)
    X_BE = ur10.fk(q)
    X_BR = X_BE.copy()
    X_BR[:3, 3] += [0.1, 0.15, -0.1]
    turned = X_BR.copy()
    c, s = np.cos(0.5), np.sin(0.5)
    turned[:3, :3] = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ X_BR[:3, :3]
    for make in (lc3sim.DlsController, lc3sim.Lc3Controller):
        commands = {}
        for axes in ("position", "pose"):
            for name, target in (("given", X_BR), ("turned", turned)):
                command, _ = make(ur10.limits, axes=axes).step(q, dq, ur10.jacobian(q), X_BE, target)
                commands[axes, name] = command
        assert commands["position", "given"].tobytes() == commands["position", "turned"].tobytes()
        assert commands["pose", "given"].tobytes() != commands["pose", "turned"].tobytes()
    with pytest.raises(ValueError, match="axes: expected one of pose, position"):
        lc3sim.Lc3Controller(ur10.limits, axes="orientation")


def ur10_urdf():
    return os.path.join(lc3sim.robots_directory(), "ur10", "ur10.urdf")


def test_a_non_finite_state_brakes_instead_of_reaching_the_lp(ur10):
    controller = lc3sim.Lc3Controller(ur10.limits)
    q = np.array(UR10_START)
    dq = np.array([np.nan, 0.5, 0, 0, 0, 0])
    command, status = controller.step(q, dq, ur10.jacobian(q), ur10.fk(q), ur10.fk(q))
    assert status == "invalid_input"
    assert command[0] == 0.0 and np.all(np.isfinite(command))


def test_traces_and_metrics_load_as_numpy_arrays_by_column_name(exact_batch):
    trace = lc3sim.load_trace(exact_batch / "out" / "py_exact-dls" / "trace.csv")
    assert trace.t.dtype == float and trace.t[1] == 0.001
    assert trace.joint_names("arm") == lc3sim.load_chain("ur10", "base_link", "tool0").joint_names
    assert trace.joints("arm", "dq_cmd").shape == (len(trace.t), 6)
    assert trace["arm.status"][0] == "ok"
    assert trace.keys()[0] == "t" and "arm.q.elbow_joint" in trace.keys()
    assert len(trace) == len(trace.t) and trace.chains() == ["arm"]
    assert repr(trace).startswith(f"Trace({len(trace.t)} steps, t 0–") and "arm (6 joints)" in repr(trace)
    metrics = lc3sim.load_metrics(exact_batch / "out" / "py_exact-dls")
    assert isinstance(metrics["chains"]["arm"]["final_q"], np.ndarray)
    summary = lc3sim.load_summary(exact_batch / "out")
    assert list(summary["run"]) == sorted(f"py_exact-{v}" for v in PYTHON_CONTROLLERS)
    assert summary["peak_cmd_acceleration_ratio"].dtype == float


def test_a_bad_trace_or_a_batch_folder_is_named_not_misread(exact_batch, tmp_path):
    with pytest.raises(FileNotFoundError, match="a batch folder, not a run: pass one of its 4 run folders"):
        lc3sim.load_trace(exact_batch / "out")
    with pytest.raises(FileNotFoundError, match="a batch folder, not a run"):
        lc3sim.load_metrics(exact_batch / "out")
    lines = (exact_batch / "out" / "py_exact-dls" / "trace.csv").read_text().splitlines()
    header = lines[0].split(",")
    elbow = header.index("arm.q.elbow_joint")
    row = lines[3].split(",")
    row[elbow] = "1.2.3"
    bad_number = tmp_path / "bad_number.csv"
    bad_number.write_text("\n".join(lines[:3] + [",".join(row)] + lines[4:]) + "\n")
    with pytest.raises(lc3sim.InputError, match=r"bad_number.csv:4: arm.q.elbow_joint: not a number: '1.2.3'"):
        lc3sim.load_trace(bad_number)
    # a short row (a trace cut off mid-line) is an error, not columns silently dropped
    short_row = tmp_path / "short_row.csv"
    short_row.write_text("\n".join(lines[:6] + [lines[6].rsplit(",", 1)[0]]) + "\n")
    with pytest.raises(lc3sim.InputError, match=f"short_row.csv:7: {len(header) - 1} fields, the header has {len(header)}"):
        lc3sim.load_trace(short_row)
    (tmp_path / "no_trace").mkdir()
    (tmp_path / "no_trace" / "metrics.json").write_text("{\"chains\": \n")
    with pytest.raises(FileNotFoundError, match="no trace.csv in this folder \\(the run was made with --no-trace\\)"):
        lc3sim.load_trace(tmp_path / "no_trace")
    with pytest.raises(lc3sim.InputError, match="metrics.json:2: not JSON"):
        lc3sim.load_metrics(tmp_path / "no_trace")
    with pytest.raises(FileNotFoundError, match="a run folder, not a batch"):
        lc3sim.load_summary(exact_batch / "out" / "py_exact-dls")
    summary_lines = (exact_batch / "out" / "summary.csv").read_text().splitlines()
    (tmp_path / "batch").mkdir()
    (tmp_path / "batch" / "summary.csv").write_text("\n".join(summary_lines[:2] + [summary_lines[2] + ",extra"]) + "\n")
    with pytest.raises(lc3sim.InputError, match="summary.csv:3: .* fields, the header has"):
        lc3sim.load_summary(tmp_path / "batch")


def test_a_batch_selects_controllers_and_shards_as_the_command_line_does(exact_batch, tmp_path,
                                                                         lc3sim_cli):
    scenario = exact_batch / "py_exact.yaml"
    lc3 = lc3sim.run(scenario, tmp_path / "lc3", controllers="lc3", trace=False)
    assert sorted(lc3["run_ids"]) == ["py_exact-custom", "py_exact-lc3_paper", "py_exact-lc3_robust"]
    halves = [lc3sim.run(scenario, tmp_path / f"s{i}", shard=(i, 2), trace=False)["run_ids"]
              for i in range(2)]
    assert sorted(halves[0] + halves[1]) == sorted(f"py_exact-{v}" for v in PYTHON_CONTROLLERS)
    assert not set(halves[0]) & set(halves[1])
    # the CLI's shard of the same batch holds the same runs
    cli = subprocess.run([lc3sim_cli, "run", str(scenario), "--shard", "1/2", "--no-trace",
                          "-o", str(tmp_path / "cli")], capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
    assert sorted(p.name for p in (tmp_path / "cli").iterdir() if p.is_dir()) == sorted(halves[1])
    with pytest.raises(lc3sim.InputError, match="lc3sim.run: controllers: no scenario has a controller 'mpc'"):
        lc3sim.run(scenario, tmp_path / "bad", controllers=["mpc"])
    with pytest.raises(lc3sim.InputError, match="shard: expected I/N"):
        lc3sim.run(scenario, tmp_path / "bad", shard="2/2")
    assert not (tmp_path / "bad").exists()


def test_a_batch_issues_the_warnings_the_command_line_prints(tmp_path):
    # damping with the svd pseudo-inverse does nothing: a scenario warning; a limits file in
    # the folder is skipped, said too
    folder = tmp_path / "project"
    folder.mkdir()
    (folder / "svd.yaml").write_text(SCENARIO.replace("name: py_exact", "name: svd").replace(
        "singular_threshold: 0.08}", "singular_threshold: 0.08, damping: 0.1}"))
    (folder / "joint_limits.yaml").write_text(
        "joint_limits:\n  elbow_joint: {has_acceleration_limits: true, max_acceleration: 2}\n")
    with pytest.warns(UserWarning) as caught:
        result = lc3sim.run(folder, tmp_path / "out", controllers="dls", trace=False)
    messages = [str(w.message) for w in caught]
    assert any("task.damping: has no effect with pseudo_inverse: svd" in m for m in messages), messages
    assert any("joint_limits.yaml is a limits file, not a scenario: skipped" in m for m in messages)
    assert result["warnings"] == messages and result["run_ids"] == ["svd-dls"]
    # another batch into the same folder: its run folders are noted, as the CLI notes them
    (tmp_path / "other.yaml").write_text(SCENARIO.replace("name: py_exact", "name: other"))
    with pytest.warns(UserWarning, match=r"also holds 1 run folder of an earlier batch \(svd-dls\)"):
        lc3sim.run(tmp_path / "other.yaml", tmp_path / "out", controllers="dls", trace=False)


def test_pandas_is_optional(exact_batch):
    pandas = pytest.importorskip("pandas")
    frame = lc3sim.load_trace(exact_batch / "out" / "py_exact-dls", pandas=True)
    assert isinstance(frame, pandas.DataFrame) and "arm.q.elbow_joint" in frame


def test_a_batch_releases_the_gil_while_it_runs(tmp_path):
    # A batch of 8 runs, one at a time; this thread looks at its folder meanwhile. With the
    # GIL held it could only look before the first run or after the summary.
    scenario = tmp_path / "gil.yaml"
    scenario.write_text(SCENARIO.replace("name: py_exact", "name: gil").replace(
        "sim: {duration: 0.4}",
        "sim: {duration: 2.0}\nsweep: {grid: {\"chains[0].task.singular_threshold\": [0.05, 0.08]}}"))
    out = tmp_path / "out"
    worker = threading.Thread(target=lc3sim.run, args=(scenario, out), kwargs={"jobs": 1})
    worker.start()
    seen_between = False
    while worker.is_alive():
        finished = list(out.glob("*/metrics.json")) if out.exists() else []
        if finished and not (out / "summary.csv").exists() and worker.is_alive():
            seen_between = True
    worker.join()
    assert (out / "summary.csv").exists()
    assert seen_between


def test_replaying_a_trace_from_python_reproduces_its_commands(exact_batch, tmp_path):
    run = exact_batch / "out" / "py_exact-lc3_robust"
    result = lc3sim.replay(run / "trace.csv", exact_batch / "py_exact.yaml", tmp_path / "replay")
    assert result["failures"] == {}
    assert "py_exact-recorded" in result["run_ids"]
    replayed = lc3sim.load_trace(tmp_path / "replay" / "py_exact-lc3_robust")
    original = lc3sim.load_trace(run)
    assert replayed.joints("arm", "dq_cmd").tobytes() == original.joints("arm", "dq_cmd").tobytes()
    recorded = lc3sim.load_metrics(tmp_path / "replay" / "py_exact-recorded")["chains"]["arm"]
    robust = lc3sim.load_metrics(run)["chains"]["arm"]
    assert recorded["peak_ratio"]["commanded"]["acceleration"] == robust["peak_ratio"]["commanded"]["acceleration"]


def test_a_log_at_another_rate_than_sim_dt_is_warned_about(exact_batch, tmp_path):
    rows = (exact_batch / "out" / "py_exact-dls" / "trace.csv").read_text().splitlines()
    log = tmp_path / "log_100hz.csv"
    log.write_text("\n".join([rows[0]] + rows[1::10]) + "\n")
    with pytest.warns(UserWarning, match=r"its rows are 10 ms apart \(the median interval\)"):
        result = lc3sim.replay(log, exact_batch / "py_exact.yaml", tmp_path / "replay")
    assert len(result["warnings"]) == 1 and "set sim.dt: 0.01" in result["warnings"][0]


def test_a_log_of_time_stamps_is_replayed_from_its_first_row(exact_batch, tmp_path):
    rows = (exact_batch / "out" / "py_exact-dls" / "trace.csv").read_text().splitlines()
    stamped = [rows[0]] + [repr(1.7e9 + float(r.split(",", 1)[0])) + "," + r.split(",", 1)[1]
                           for r in rows[1:]]
    log = tmp_path / "stamped.csv"
    log.write_text("\n".join(stamped) + "\n")
    with pytest.warns(UserWarning, match=r"stamped.csv: its t starts at 1700000000 s"):
        lc3sim.replay(log, exact_batch / "py_exact.yaml", tmp_path / "replay")
    t = lc3sim.load_trace(tmp_path / "replay" / "py_exact-dls").t
    assert t[0] == 0.0 and abs(t[-1] - float(rows[-1].split(",", 1)[0])) < 3e-7


def test_a_log_written_from_arrays_replays_as_the_trace_it_came_from(exact_batch, tmp_path):
    run = exact_batch / "out" / "py_exact-lc3_robust"
    trace = lc3sim.load_trace(run)
    joints = trace.joint_names("arm", "q")
    arm = {"joints": joints, "q": trace.joints("arm", "q"), "dq": trace.joints("arm", "dq"),
           "dq_cmd": trace.joints("arm", "dq_cmd")}
    log = tmp_path / "from_arrays.csv"
    lc3sim.write_log(log, trace.t, {"arm": arm})
    lc3sim.replay(log, exact_batch / "py_exact.yaml", tmp_path / "arrays")
    lc3sim.replay(run / "trace.csv", exact_batch / "py_exact.yaml", tmp_path / "trace")
    for variant in ("lc3_robust", "dls", "recorded"):
        from_arrays = lc3sim.load_trace(tmp_path / "arrays" / f"py_exact-{variant}")
        from_trace = lc3sim.load_trace(tmp_path / "trace" / f"py_exact-{variant}")
        assert from_arrays.joints("arm", "dq_cmd").tobytes() == from_trace.joints("arm", "dq_cmd").tobytes()
    assert not list(tmp_path.glob("*.part"))


def test_write_log_names_a_bad_argument_and_writes_nothing(tmp_path):
    log = tmp_path / "bad.csv"
    good = {"joints": ["a", "b"], "q": np.zeros((3, 2)), "dq": np.zeros((3, 2))}
    cases = {
        r"chains\['arm'\]\['q'\]: expected 3 × 2 \(rows of t × joints\), got 3 × 3":
            dict(good, q=np.zeros((3, 3))),
        r"chains\['arm'\]\['dq'\]: not finite at row 1, column 0: nan":
            dict(good, dq=np.array([[0, 0], [np.nan, 0], [0, 0]])),
        r"chains\['arm'\]: 'dq' is required \(positions only\? numpy.gradient":
            {"joints": ["a", "b"], "q": np.zeros((3, 2))},
        r"chains\['arm'\]: unknown key 'effort'": dict(good, effort=np.zeros((3, 2))),
        r"chains\['arm'\]\['joints'\]": dict(good, joints=[]),
    }
    for message, arm in cases.items():
        with pytest.raises(ValueError, match=message):
            lc3sim.write_log(log, [0.0, 0.1, 0.2], {"arm": arm})
    with pytest.raises(ValueError, match=r"chains: expected \{chain name"):
        lc3sim.write_log(log, [0.0, 0.1, 0.2], [good])
    with pytest.raises(ValueError, match=r"t: does not increase at row 2: 0.1 after 0.1"):
        lc3sim.write_log(log, [0.0, 0.1, 0.1], {"arm": good})
    assert not log.exists() and not list(tmp_path.iterdir())


def test_a_bad_log_is_exit_2_naming_file_line_and_column_with_nothing_written(
        exact_batch, tmp_path, lc3sim_cli):
    original = (exact_batch / "out" / "py_exact-dls" / "trace.csv").read_text().splitlines()
    header = original[0].split(",")
    column = header.index("arm.q.elbow_joint")
    cases = {
        "nan": (lambda rows: rows[5].__setitem__(column, "nan"), ":6: column"),
        "time": (lambda rows: rows[3].__setitem__(0, "0"), ":4: column 1 (t): time does not increase"),
        "missing": (lambda rows: [r.pop(column) for r in rows], ":1: header: missing column 'arm.q.elbow_joint'"),
        "joint": (lambda rows: rows[0].__setitem__(column, "arm.q.elbow"), "has no joint 'elbow'"),
    }
    for name, (corrupt, expected) in cases.items():
        rows = [line.split(",") for line in original]
        corrupt(rows)
        log = tmp_path / f"{name}.csv"
        log.write_text("\n".join(",".join(r) for r in rows) + "\n")
        out = tmp_path / f"out-{name}"
        process = subprocess.run([lc3sim_cli, "replay", str(log), "--scenario",
                                  str(exact_batch / "py_exact.yaml"), "-o", str(out)],
                                 capture_output=True, text=True)
        assert process.returncode == 2, process.stderr
        assert f"{log}{expected}" in process.stderr or expected in process.stderr, process.stderr
        assert str(log) in process.stderr
        assert not out.exists()
        with pytest.raises(lc3sim.InputError, match=str(log)):
            lc3sim.replay(log, exact_batch / "py_exact.yaml", out)
        assert not out.exists()
