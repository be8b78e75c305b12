"""The module's checks of what it is given: chain and joint names with '.', write_log's
names, paths of every kind, jobs, metrics.json's lists, a trace that is not UTF-8 or has a
column twice, a joint named status, and controller options of the wrong kind or that a
scenario file refuses."""
import json
import os
import pathlib

import numpy as np
import pytest

import lc3sim

UR10_JOINTS = ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
               "wrist_2_joint", "wrist_3_joint"]
# Three UR10s whose chain names hold '.'; "x.q.y" and "x.dq.y" run into each other: the
# column x.q.y.q.<joint> also splits as chain "x", joint "y.q.<joint>", with the column
# x.dq.y.q.<joint> (chain "x.dq.y"'s) beside it, so only metrics.json tells them apart.
DOTTED = """name: dotted
sim: {engine: kinematic, duration: 0.02}
robots:
  - {name: a, model: ur10}
  - {name: b, model: ur10, position: [2, 0, 0]}
  - {name: c, model: ur10, position: [4, 0, 0]}
controllers: [{name: dls, type: dls}]
chains:
  - {name: right.arm, robot: a, base_link: base_link, tip_link: tool0,
     start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0]}, targets: [{position: [0.1, 0, 0]}]}
  - {name: x.q.y, robot: b, base_link: base_link, tip_link: tool0,
     start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0]}, targets: [{position: [0.1, 0, 0]}]}
  - {name: x.dq.y, robot: c, base_link: base_link, tip_link: tool0,
     start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0]}, targets: [{position: [0.1, 0, 0]}]}
"""
ONE_ARM = """name: one_arm
sim: {engine: kinematic, duration: 0.02}
robots: [{name: ur10, model: ur10}]
controllers: [{name: dls, type: dls}]
chains:
  - {name: right.arm, base_link: base_link, tip_link: tool0,
     start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0]}, targets: [{position: [0.1, 0, 0]}]}
"""


@pytest.fixture(scope="module")
def dotted(tmp_path_factory):
    folder = tmp_path_factory.mktemp("dotted")
    (folder / "dotted.yaml").write_text(DOTTED)
    (folder / "one_arm.yaml").write_text(ONE_ARM)
    result = lc3sim.run([folder / "dotted.yaml", folder / "one_arm.yaml"], folder / "out", jobs=1)
    assert result["failures"] == {}
    return folder


def good_arm(rows=3):
    return {"joints": ["a", "b"], "q": np.zeros((rows, 2)), "dq": np.zeros((rows, 2))}


# 1. chains whose names hold '.'

def test_a_chain_name_with_dots_is_found_in_the_trace(dotted):
    run = dotted / "out" / "one_arm-dls"
    for source in (run, run / "trace.csv"):  # metrics.json's chains, and the columns'
        trace = lc3sim.load_trace(source)
        assert trace.chains() == ["right.arm"]
        assert trace.joint_names("right.arm") == UR10_JOINTS
        assert trace.joints("right.arm", "dq_cmd").shape == (len(trace), 6)
        assert "chains: right.arm (6 joints)" in repr(trace)


def test_a_run_folder_takes_its_chains_from_metrics_json(dotted):
    run = dotted / "out" / "dotted-dls"
    trace = lc3sim.load_trace(run)
    assert trace.chains() == ["right.arm", "x.q.y", "x.dq.y"]
    for chain in trace.chains():
        assert trace.joint_names(chain) == UR10_JOINTS
        assert trace.joint_names(chain, "dq") == UR10_JOINTS
    assert np.array_equal(trace.joints("x.q.y", "q")[:, 2], trace["x.q.y.q.elbow_joint"])
    assert "x.q.y (6 joints), x.dq.y (6 joints)" in repr(trace)
    # without metrics.json the columns alone are ambiguous here; the rule of Trace's
    # docstring takes the first split with a dq column beside it
    assert lc3sim.load_trace(run / "trace.csv").chains()[0] == "right.arm"


def test_joint_names_with_dots_and_nested_chain_names_are_found_from_the_columns(tmp_path):
    log = tmp_path / "log.csv"
    chains = {"right.arm": {"joints": ["shoulder.pan", "q.elbow"], "q": np.ones((3, 2)),
                            "dq": np.zeros((3, 2)), "dq_cmd": np.zeros((3, 2))},
              "right": {"joints": ["k"], "q": np.ones((3, 1)), "dq": np.zeros((3, 1))}}
    lc3sim.write_log(log, [0.0, 0.1, 0.2], chains)
    trace = lc3sim.load_trace(log)
    assert trace.chains() == ["right.arm", "right"]
    assert trace.joint_names("right.arm") == ["shoulder.pan", "q.elbow"]
    assert trace.joint_names("right.arm", "dq_cmd") == ["shoulder.pan", "q.elbow"]
    assert trace.joint_names("right") == ["k"]
    assert repr(trace).endswith("chains: right.arm (2 joints), right (1 joints); 9 columns: .keys())")


def test_a_log_of_a_dotted_chain_replays(dotted, tmp_path):
    trace = lc3sim.load_trace(dotted / "out" / "one_arm-dls")
    arm = {"joints": trace.joint_names("right.arm"), "q": trace.joints("right.arm", "q"),
           "dq": trace.joints("right.arm", "dq")}
    lc3sim.write_log(tmp_path / "log.csv", trace.t, {"right.arm": arm})
    result = lc3sim.replay(tmp_path / "log.csv", dotted / "one_arm.yaml", tmp_path / "replay")
    assert result["failures"] == {} and result["run_ids"] == ["one_arm-dls"]


# 2. write_log's names

@pytest.mark.parametrize("joints, message", [
    (["a,b", "c"], r"\['joints'\]\[0\]: holds ',', which a column name of the CSV header cannot, got 'a,b'"),
    (["a", "b\nc"], r"\['joints'\]\[1\]: holds '\\n'"),
    (["a", "b\rc"], r"\['joints'\]\[1\]: holds '\\r'"),
    (['a"', "b"], r"\['joints'\]\[0\]: holds '\"'"),
    ([" a", "b"], r"\['joints'\]\[0\]: leading or trailing spaces, which the replay strips"),
    (["a", "b "], r"\['joints'\]\[1\]: leading or trailing spaces"),
    (["a", ""], r"\['joints'\]\[1\]: an empty name"),
    (["a", "a"], r"\['joints'\]\[1\]: 'a' appears twice \(also \[0\]\)"),
])
def test_write_log_refuses_a_joint_name_a_csv_header_cannot_carry(tmp_path, joints, message):
    with pytest.raises(ValueError, match=r"write_log: chains\['arm'\]" + message):
        lc3sim.write_log(tmp_path / "log.csv", [0.0, 0.1, 0.2], {"arm": dict(good_arm(), joints=joints)})
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("chains, error, message", [
    ({"": good_arm()}, ValueError, r"chains\[''\]: chain names \(as a scenario's\) hold letters"),
    ({"a,b": good_arm()}, ValueError, r"chains\['a,b'\]: chain names"),
    ({" arm": good_arm()}, ValueError, r"chains\[' arm'\]: chain names"),
    ({".arm": good_arm()}, ValueError, r"chains\['.arm'\]: chain names .* do not start with '.'"),
    ({3: good_arm()}, TypeError, r"chains: chain names are strings, got 3 \(int\)"),
    ({"arm": [good_arm()]}, TypeError, r"chains\['arm'\]: expected \{'joints': \[...\], 'q': ..., 'dq': ...\}, got list"),
    ({"arm": dict(good_arm(), joints=["a", 2])}, TypeError, r"chains\['arm'\]\['joints'\]\[1\]: expected a joint name \(a string\), got 2"),
    ({"arm": dict(good_arm(), joints="ab")}, TypeError, r"chains\['arm'\]\['joints'\]: expected a list of joint names, got str"),
    ({"arm": dict(good_arm(), q=[[0, 0], [0], [0, 0]])}, ValueError, r"chains\['arm'\]\['q'\]: expected numbers"),
    ({"a": dict(good_arm(), joints=["q.b", "c"]), "a.q": dict(good_arm(), joints=["b", "d"])},
     ValueError, r"chains: the column 'a.q.q.b' would appear twice"),
])
def test_write_log_refuses_a_bad_chain_with_its_name(tmp_path, chains, error, message):
    with pytest.raises(error, match="write_log: " + message):
        lc3sim.write_log(tmp_path / "log.csv", [0.0, 0.1, 0.2], chains)
    assert not list(tmp_path.iterdir())


def test_write_log_writes_utf8_names(tmp_path):
    log = tmp_path / "log.csv"
    lc3sim.write_log(log, [0.0, 0.1], {"arm": dict(good_arm(2), joints=["épaule", "coude"])})
    assert log.read_bytes().startswith("t,arm.q.épaule,arm.q.coude,".encode())
    assert lc3sim.load_trace(log).joint_names("arm") == ["épaule", "coude"]


# 3. paths

def test_every_path_argument_takes_str_bytes_and_path_like(dotted, tmp_path):
    out = dotted / "out"
    log = os.fsencode(tmp_path / "log.csv")
    lc3sim.write_log(log, [0.0, 0.1], {"arm": good_arm(2)})
    assert (tmp_path / "log.csv").exists() and not list(tmp_path.glob("*.part"))
    for form in (os.fsencode, str, pathlib.Path):
        assert lc3sim.load_trace(form(out / "one_arm-dls")).chains() == ["right.arm"]
        assert lc3sim.load_trace(form(out / "one_arm-dls" / "trace.csv")).chains() == ["right.arm"]
        assert lc3sim.load_metrics(form(out / "one_arm-dls"))["run"] == "one_arm-dls"
        assert "one_arm-dls" in lc3sim.load_summary(form(out))["run"]
    with pytest.raises(FileNotFoundError, match="a batch folder, not a run"):
        lc3sim.load_trace(os.fsencode(out))
    scenario = os.fsencode(dotted / "one_arm.yaml")
    result = lc3sim.run(scenario, os.fsencode(tmp_path / "bytes"), trace=False)
    assert result["run_ids"] == ["one_arm-dls"]
    # recorded as `lc3sim run --no-trace` records it, so that merge tells such shards apart
    assert json.loads((tmp_path / "bytes" / "batch.json").read_text())["no_trace"] is True
    assert not (tmp_path / "bytes" / "one_arm-dls" / "trace.csv").exists()
    result = lc3sim.run([scenario, pathlib.Path(dotted / "dotted.yaml")], tmp_path / "list", trace=False)
    assert sorted(result["run_ids"]) == ["dotted-dls", "one_arm-dls"]
    trace = lc3sim.load_trace(out / "one_arm-dls")
    lc3sim.write_log(tmp_path / "arm.csv", trace.t, {"right.arm": {
        "joints": UR10_JOINTS, "q": trace.joints("right.arm", "q"), "dq": trace.joints("right.arm", "dq")}})
    result = lc3sim.replay(os.fsencode(tmp_path / "arm.csv"), scenario, os.fsencode(tmp_path / "replay"))
    assert result["failures"] == {}


@pytest.mark.parametrize("call, where", [
    (lambda d: lc3sim.write_log(3, [0.0], {"arm": good_arm(1)}), "write_log: path"),
    (lambda d: lc3sim.run(3, d), "run: paths: expected a path .* or a list of them, got int"),
    (lambda d: lc3sim.run([d / "one_arm.yaml", None], d), r"run: paths\[1\]: expected a path"),
    (lambda d: lc3sim.run(d / "one_arm.yaml", 1.5), "run: output_dir"),
    (lambda d: lc3sim.replay(None, d / "one_arm.yaml", d), "replay: log"),
    (lambda d: lc3sim.replay(d / "log.csv", ["x.yaml"], d), "replay: scenario"),
    (lambda d: lc3sim.replay(d / "log.csv", d / "one_arm.yaml", 7), "replay: output_dir"),
    (lambda d: lc3sim.load_trace(None), "load_trace: path"),
    (lambda d: lc3sim.load_metrics(1), "load_metrics: path"),
    (lambda d: lc3sim.load_summary(["out"]), "load_summary: batch_dir"),
])
def test_a_path_of_another_type_is_a_type_error_naming_the_argument(dotted, call, where):
    with pytest.raises(TypeError, match=where):
        call(dotted)


# 4. metrics.json's lists

def test_metrics_lists_with_nulls_are_arrays_and_lists_of_strings_stay_lists(dotted):
    metrics = lc3sim.load_metrics(dotted / "out" / "one_arm-dls")
    arm = metrics["chains"]["right.arm"]
    assert isinstance(arm["jerk_max"], np.ndarray) and np.isnan(arm["jerk_max"]).all()
    assert not np.isfinite(arm["jerk_max"]).any()  # a list of None failed here
    assert arm["joints"] == UR10_JOINTS and arm["warnings"] == [] and metrics["sweep_grid"] == []
    assert arm["final_q"].dtype == float
    assert isinstance(arm["joint_peak_ratio"]["commanded"]["velocity"], np.ndarray)


def test_metrics_lists_follow_the_documented_rule(tmp_path):
    (tmp_path / "metrics.json").write_text(json.dumps({
        "run": "r", "sweep_grid": [], "nulls": [None, None], "flags": [True, False],
        "chains": {"arm": {"joints": ["a", "b"], "jerk_max": [None, None],
                           "ddq_max": [None, 2.5], "q_min": [-1, 0.5], "warnings": ["w"],
                           "per_joint": {"peak": []}, "odd": [None, None, None]}}}))
    metrics = lc3sim.load_metrics(tmp_path)
    arm = metrics["chains"]["arm"]
    assert np.isnan(arm["jerk_max"]).all() and arm["jerk_max"].shape == (2,)
    assert np.isnan(arm["ddq_max"][0]) and arm["ddq_max"][1] == 2.5
    assert arm["q_min"].tolist() == [-1.0, 0.5]
    assert arm["warnings"] == ["w"] and arm["joints"] == ["a", "b"]
    assert arm["per_joint"]["peak"] == [] and metrics["sweep_grid"] == []
    assert arm["odd"] == [None, None, None] and metrics["nulls"] == [None, None]
    assert metrics["flags"] == [True, False]


# 5. a trace that is not UTF-8 or has a column twice

def test_a_trace_that_is_not_utf8_is_an_input_error_with_its_line(dotted, tmp_path):
    lines = (dotted / "out" / "one_arm-dls" / "trace.csv").read_bytes().splitlines(keepends=True)
    bad = tmp_path / "latin1.csv"
    bad.write_bytes(b"".join(lines[:4] + [b"\xe9" + lines[4]] + lines[5:]))
    with pytest.raises(lc3sim.InputError, match=f"{bad}:5: not UTF-8 text: byte 0xe9 at byte 1"):
        lc3sim.load_trace(bad)
    with pytest.raises(lc3sim.InputError, match="batch/summary.csv:5: not UTF-8"):
        lc3sim.load_summary(_batch_with(tmp_path, bad.read_bytes()))  # summary.csv: the same reader
    (tmp_path / "m").mkdir()
    (tmp_path / "m" / "metrics.json").write_bytes(b'{\n"run": "\xff"}\n')
    with pytest.raises(lc3sim.InputError, match="metrics.json:2: not UTF-8 text: byte 0xff at byte 9"):
        lc3sim.load_metrics(tmp_path / "m")


def _batch_with(tmp_path, summary):
    (tmp_path / "batch").mkdir()
    (tmp_path / "batch" / "summary.csv").write_bytes(summary)
    return tmp_path / "batch"


def test_a_column_twice_is_an_input_error_naming_it(dotted, tmp_path):
    lines = (dotted / "out" / "one_arm-dls" / "trace.csv").read_text().splitlines()
    header = lines[0].split(",")
    header[5] = header[2]
    twice = tmp_path / "twice.csv"
    twice.write_text("\n".join([",".join(header)] + lines[1:]) + "\n")
    with pytest.raises(lc3sim.InputError, match=rf"{twice}:1: column 6 \({header[2]}\): the column "
                                                r"appears twice \(also column 3\)"):
        lc3sim.load_trace(twice)


# 6. jobs

@pytest.mark.parametrize("jobs", [-5, -1, 1025, True, 1.5, "2", None])
def test_jobs_out_of_the_command_lines_range_is_a_value_error(dotted, tmp_path, jobs):
    with pytest.raises(ValueError, match=rf"run: jobs: expected a whole number from 1 to 1024 \(0: all cores\), got {jobs!r}"):
        lc3sim.run(dotted / "one_arm.yaml", tmp_path / "out", jobs=jobs)
    with pytest.raises(ValueError, match="replay: jobs: expected"):
        lc3sim.replay(dotted / "log.csv", dotted / "one_arm.yaml", tmp_path / "out", jobs=jobs)
    assert not (tmp_path / "out").exists()


def test_jobs_takes_numpy_integers(dotted, tmp_path):
    result = lc3sim.run(dotted / "one_arm.yaml", tmp_path / "out", jobs=np.int64(1), trace=False)
    assert result["run_ids"] == ["one_arm-dls"]


# 7. controller options of the wrong kind

@pytest.mark.parametrize("options, error, message", [
    (dict(gains=[2.0, 1.0]), ValueError, "Lc3Controller: gains: expected one number or 6, got 2"),
    (dict(gains=np.ones((2, 3))), ValueError, "Lc3Controller: gains: expected one number or 6, got 2 × 3"),
    (dict(gains="2"), TypeError, "Lc3Controller: gains: expected one number or 6, got '2'"),
    (dict(gains=[1, 1, 1, "1", 1, 1]), TypeError, r"Lc3Controller: gains\[3\]: expected a number, got '1'"),
    (dict(recovery="yes"), TypeError, "Lc3Controller: recovery: expected True or False, got 'yes'"),
    (dict(viability=None), TypeError, "Lc3Controller: viability: expected True or False, got None"),
    (dict(jerk_limit=1), TypeError, "Lc3Controller: jerk_limit: expected True or False, got 1"),
    (dict(dt="0.001"), TypeError, "Lc3Controller: dt: expected a number, got '0.001'"),
    (dict(k_max=True), TypeError, "Lc3Controller: k_max: expected a number, got True"),
    (dict(damping=None), TypeError, "Lc3Controller: damping: expected a number, got None"),
    (dict(objective=3), TypeError, r"Lc3Controller: objective: expected a name \(a string\), got 3"),
])
def test_a_controller_option_of_the_wrong_kind_is_named(ur10, options, error, message):
    with pytest.raises(error, match=message):
        lc3sim.Lc3Controller(ur10.limits, **options)


def test_dls_options_are_checked_alike_and_numbers_of_numpy_are_numbers(ur10):
    with pytest.raises(TypeError, match="DlsController: nullspace_gain: expected a number, got '1'"):
        lc3sim.DlsController(ur10.limits, nullspace_gain="1")
    with pytest.raises(TypeError, match="DlsController: unknown option 'recovery'"):
        lc3sim.DlsController(ur10.limits, recovery=True)
    assert lc3sim.DlsController(ur10.limits, nullspace_gain=np.int64(1), dt=np.float32(0.002)).mode == "baseline"
    assert lc3sim.Lc3Controller(ur10.limits, gains=np.arange(6), viability=np.bool_(False)).mode == "custom"
    assert lc3sim.Lc3Controller(ur10.limits, gains=(1, 2, 3, 4, 5, 6), k_max=1).mode == "robust"


# 7b. a value outside its range, or a name outside its choices: the class's name first,
# whichever check finds it (the C++ constructors', the parameters' or this module's), and
# the number as it was given (not -1.000000, nor 0.000000 for 1e-09)

@pytest.mark.parametrize("make, options, message", [
    ("Lc3Controller", dict(k_max=-1), "Lc3Controller: k_max must be finite and ≥ 0, got -1$"),
    ("Lc3Controller", dict(nullspace_weight=-1e-09), "Lc3Controller: nullspace_weight C_u must be finite and ≥ 0, got -1e-09$"),
    ("Lc3Controller", dict(velocity_source="filtered", velocity_filter_gain=1.0000001),
     r"Lc3Controller: velocity_filter_gain α must be in \(0, 1\], got 1.0000001$"),
    ("Lc3Controller", dict(damping=-1), "Lc3Controller: damping λ must be finite and > 0, got -1$"),
    ("Lc3Controller", dict(dt=0), "Lc3Controller: dt must be a positive number, got 0$"),
    ("Lc3Controller", dict(objective="fastest"), "Lc3Controller: objective: expected one of box, direction, aligned, linear_first, got 'fastest'$"),
    ("DlsController", dict(nullspace_gain=-2.5), "DlsController: nullspace_gain must be finite and ≥ 0, got -2.5$"),
    ("DlsController", dict(singular_threshold=-1), "DlsController: singular_threshold s_ε must be finite and > 0, got -1$"),
    ("DlsController", dict(nullspace="none"), "DlsController: nullspace: expected one of damped, exact, got 'none'$"),
])
def test_out_of_range_values_are_named_by_the_class(ur10, make, options, message):
    with pytest.raises(ValueError, match=message):
        getattr(lc3sim, make)(ur10.limits, **options)


# 8. options a scenario file refuses together

@pytest.mark.parametrize("mode, options, message", [
    ("paper", dict(velocity_tolerance=0.3),
     r"velocity_tolerance: has no effect with velocity_source: measured \(it bounds how far "
     r"velocity_source: commanded trusts the previous command\)"),
    ("robust", dict(velocity_source="filtered", velocity_tolerance=0.3),
     "velocity_tolerance: has no effect with velocity_source: filtered"),
    ("robust", dict(velocity_filter_gain=0.3),
     r"velocity_filter_gain: has no effect with velocity_source: commanded \(it is the α of "
     r"velocity_source: filtered\)"),
    ("paper", dict(velocity_filter_gain=0.3), "velocity_filter_gain: has no effect with velocity_source: measured"),
    ("robust", dict(jerk_limit=True),
     "jerk_limit: True, but the limits have no jerk limit on any joint, so it would run without one"),
])
def test_options_a_scenario_file_refuses_are_refused_with_its_reasons(ur10, mode, options, message):
    with pytest.raises(ValueError, match="Lc3Controller: " + message):
        lc3sim.Lc3Controller(ur10.limits, mode, **options)


def test_the_modes_defaults_and_consistent_options_are_taken(ur10):
    assert lc3sim.Lc3Controller(ur10.limits).mode == "robust"
    assert lc3sim.Lc3Controller(ur10.limits, "paper").mode == "paper"
    assert lc3sim.Lc3Controller(ur10.limits, velocity_tolerance=0.3).mode == "robust"
    assert lc3sim.Lc3Controller(ur10.limits, "paper", velocity_source="commanded",
                                velocity_tolerance=0.3).mode == "custom"
    assert lc3sim.Lc3Controller(ur10.limits, velocity_source="filtered",
                                velocity_filter_gain=0.3).mode == "custom"
    assert lc3sim.Lc3Controller(ur10.limits, jerk_limit=False).mode == "robust"
    limits = ur10.limits
    limits.jerk_max = np.array([np.inf, np.inf, 20.0, np.inf, np.inf, np.inf])
    assert lc3sim.Lc3Controller(limits, jerk_limit=True).mode == "robust"


def test_a_chains_limits_are_a_copy():
    arm = lc3sim.load_chain("ur10", "base_link", "tool0")
    limits = arm.limits
    limits.ddq_max = np.full(6, 1.0)
    limits.q_min = np.zeros(2)  # a bad edit of the copy must not break the chain
    assert np.all(arm.limits.ddq_max == 5.0)
    lc3sim.DlsController(arm.limits)


def test_a_pose_that_is_not_rigid_is_named():
    arm = lc3sim.load_chain("ur10", "base_link", "tool0")
    q = np.array([0.3, -1.2, 1.5, -1.9, -1.4, 0.2])
    X = arm.fk(q)
    target = X.copy()
    target[:3, 3] += [0.1, 0, 0]
    controller = lc3sim.Lc3Controller(arm.limits)
    for bad in (np.zeros((3, 3)), np.diag([-1.0, 1.0, 1.0]) @ X[:3, :3]):
        wrong = target.copy()
        wrong[:3, :3] = bad
        with pytest.raises(ValueError, match="X_BR: the 3 × 3 block is not a rotation"):
            controller.step(q, np.zeros(6), arm.jacobian(q), X, wrong)
    nan = target.copy()
    nan[0, 0] = np.nan  # a non-finite pose is the step's invalid input, as before
    assert controller.step(q, np.zeros(6), arm.jacobian(q), X, nan)[1] == "invalid_input"
    assert controller.step(q, np.zeros(6), arm.jacobian(q), X, target.astype(np.float32))[1] == "ok"


def test_dls_refuses_a_gain_or_threshold_a_scenario_refuses():
    limits = lc3sim.load_chain("ur10", "base_link", "tool0").limits
    with pytest.raises(ValueError, match="nullspace_gain must be finite"):
        lc3sim.DlsController(limits, nullspace_gain=float("nan"))
    with pytest.raises(ValueError, match="singular_threshold"):
        lc3sim.DlsController(limits, singular_threshold=-1.0)


def test_a_limits_file_replaces_the_one_beside_the_urdf_as_in_a_scenario(tmp_path):
    limits = tmp_path / "joint_limits.yaml"
    limits.write_text("joint_limits:\n  shoulder_pan_joint: {has_acceleration_limits: true, "
                      "max_acceleration: 2.5}\n")
    chain = lc3sim.load_chain("ur10", "base_link", "tool0", limits_file=str(limits))
    assert chain.limits.ddq_max[0] == 2.5
    assert not np.isfinite(chain.limits.ddq_max[1:]).any()  # not the built-in limits.yaml's 5
    with pytest.raises(ValueError, match="joint 1: acceleration limit must be finite"):
        lc3sim.DlsController(chain.limits)  # as lc3sim run refuses the same file
    limits.write_text("robot: ur10\njoints:\n  elbow_jiont: {ddq_max: 1.0}\n")
    with pytest.raises(lc3sim.InputError, match="did you mean 'elbow_joint'"):
        lc3sim.load_chain("ur10", "base_link", "tool0", limits_file=str(limits))
    limits.write_text("joint_limits:\n  finger: {has_acceleration_limits: true, "
                      "max_acceleration: 1.0}\n")
    with pytest.warns(UserWarning, match="has no joint 'finger'"):
        lc3sim.load_chain("ur10", "base_link", "tool0", limits_file=str(limits))


LONG = """name: long
sim: {engine: kinematic, duration: 60.0}
robots: [{name: ur10, model: ur10}]
sweep: {random: {count: 40, ranges: {"chains[0].task.gains": [1, 2]}}}
controllers: [{name: dls, type: dls}]
chains:
  - {name: arm, base_link: base_link, tip_link: tool0, task: {gains: 1},
     start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0]}, targets: [{position: [0.1, 0.1, 0]}]}
"""


def test_ctrl_c_stops_a_batch_as_it_stops_the_command_and_the_next_one_runs(tmp_path):
    import signal
    import threading
    (tmp_path / "long.yaml").write_text(LONG)
    # Ctrl-C while the first of 40 one-minute runs goes on (each takes far longer than this)
    threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    with pytest.raises(KeyboardInterrupt):
        lc3sim.run(tmp_path / "long.yaml", tmp_path / "out", jobs=1, trace=False)
    batch = json.loads((tmp_path / "out" / "batch.json").read_text())
    assert batch["interrupted"] == {"runs_planned": 40}
    assert len(batch["runs"]) < 40
    # the stop is withdrawn: the next batch runs whole
    result = lc3sim.run(_short_scenario(tmp_path), tmp_path / "next", jobs=1, trace=False)
    assert result["runs"] == 1 and not result["failures"]


def _short_scenario(folder):
    path = folder / "short.yaml"
    path.write_text(LONG.replace("duration: 60.0", "duration: 0.05").replace("count: 40", "count: 1"))
    return path


def test_a_joint_named_status_loads_as_numbers_and_the_step_status_as_text(tmp_path):
    # `arm.q.status` is a joint's positions; `b.q.status` is chain "b.q"'s step status
    trace = tmp_path / "status_joint.csv"
    trace.write_text("t,arm.q.status,arm.status,b.q.status\n0,0.25,ok,recovered\n"
                     "0.001,0.5,lp_infeasible,ok\n")
    loaded = lc3sim.load_trace(trace)
    assert loaded["arm.q.status"].tolist() == [0.25, 0.5]
    assert loaded["arm.status"].tolist() == ["ok", "lp_infeasible"]
    assert loaded["b.q.status"].tolist() == ["recovered", "ok"]
    trace.write_text("t,arm.q.status\n0,0.25\n0.001,ok\n")
    with pytest.raises(lc3sim.InputError, match=f"{trace}:3: arm.q.status: not a number: 'ok'"):
        lc3sim.load_trace(trace)
