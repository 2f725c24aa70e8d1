# SPDX-License-Identifier: Apache-2.0
"""The noisefarm Python package against the CLI: the same samples, the same pixels as the EXR it
writes, the same jobs and the same errors as ValueError; NumPy broadcasting and grids, Ctrl-C,
and its type stubs. Run by CTest with the package on PYTHONPATH and the CLI in
$NOISEFARM_EXECUTABLE."""
import ast
import inspect
import json
import os
import re
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import OpenImageIO as oiio
import pytest

import noisefarm

CLI = os.environ["NOISEFARM_EXECUTABLE"]


def cli(*args, stdin=""):
    return subprocess.run([CLI, *args], input=stdin, capture_output=True, text=True, check=False)


def test_devices_are_the_cli_list():
    import json

    assert [d["id"] for d in noisefarm.devices()] == [
        d["id"] for d in json.loads(cli("devices", "--json").stdout)
    ]
    assert cli("--version").stdout.splitlines()[0] == f"noisefarm {noisefarm.__version__}"


@pytest.mark.parametrize(
    "name, dims, params",
    [("perlin", 3, {}), ("value", 2, {"interp": "catmull-rom"}), ("worley", 2, {"metric": "manhattan"}),
     ("perlin-improved", 1, {})],
)
def test_sample_equals_the_cli(name, dims, params):
    rng = np.random.default_rng(5)
    points = rng.uniform(-40, 40, size=(200, dims))
    values = noisefarm.sample(name, points if dims > 1 else points[:, 0], seed=11, **params)
    assert values.shape == (200,) and values.dtype == np.float32
    args = ["sample", "--noise", name, "--seed", "11"]
    for key, value in params.items():
        args += ["--param", f"{key}={value}"]
    text = "\n".join(",".join(repr(c) for c in p) for p in points)
    expected = np.array(cli(*args, stdin=text).stdout.split(), dtype=np.float32)
    np.testing.assert_array_equal(values, expected)


def test_sample_derivatives_are_the_cli_gradients():
    points = np.array([[0.3, 1.7, -2.2], [10.25, -3.5, 0.75]])
    values, gradients = noisefarm.sample("perlin", points, seed=3, derivatives=True)
    assert gradients.shape == (2, 3)
    lines = cli("sample", "--noise", "perlin", "--seed", "3", "--derivatives",
                stdin="0.3,1.7,-2.2\n10.25,-3.5,0.75\n").stdout.split()
    expected = np.array([line.split(",") for line in lines], dtype=np.float32)
    np.testing.assert_array_equal(values, expected[:, 0])
    np.testing.assert_array_equal(gradients, expected[:, 1:])


def test_render_image_equals_the_exr_the_cli_writes(tmp_path):
    job = {"output": {"width": 40, "height": 24, "frames": "1-3", "path": str(tmp_path / "n.####.exr")},
           "pattern": {"type": "fbm", "octaves": 4, "seed": 9}}
    image = noisefarm.render_image(job, frame=2)
    assert image.shape == (24, 40, 4) and image.dtype == np.float32
    sets = ["--set", f"output.path={tmp_path / 'n.####.exr'}", "--set", "output.width=40",
            "--set", "output.height=24", "--set", "output.frames=2", "--set", "pattern.type=fbm",
            "--set", "pattern.octaves=4", "--set", "pattern.seed=9"]
    result = cli("render", "--quiet", "--preview", "none", *sets)
    assert result.returncode == 0, result.stderr
    written = oiio.ImageInput.open(str(tmp_path / "n.0002.exr"))
    pixels = written.read_image(format="float")
    written.close()
    # The file holds half floats: the array rounded to half is exactly what it holds.
    np.testing.assert_array_equal(image.astype(np.float16).astype(np.float32), pixels)


def test_render_writes_the_frames_and_reports_progress(tmp_path):
    job = {"output": {"width": 16, "height": 8, "frames": "1-4", "path": str(tmp_path / "f.####.exr")},
           "pattern": {"type": "perlin"}}
    seen = []
    stats = noisefarm.render(job, frames=[2, 3], progress=lambda frame, done, total: seen.append((done, total)))
    assert sorted(os.listdir(tmp_path)) == ["f.0002.exr", "f.0003.exr"]
    assert seen == [(1, 2), (2, 2)]
    assert sum(d["frames"] for d in stats["devices"]) == 2


def test_a_failing_progress_callback_stops_the_render_with_its_exception(tmp_path):
    job = {"output": {"width": 16, "height": 8, "frames": "1-20", "path": str(tmp_path / "f.####.exr")},
           "pattern": {"type": "perlin"}}

    def fail(frame, done, total):
        raise KeyError("stop here")

    with pytest.raises(KeyError, match="stop here"):
        noisefarm.render(job, progress=fail)
    assert len(os.listdir(tmp_path)) < 20


def test_bad_input_raises_value_error_naming_the_key(tmp_path):
    with pytest.raises(ValueError, match="interp") as raised:
        noisefarm.sample("value", np.zeros((3, 2)), interp="cubicle")
    expected = cli("sample", "--noise", "value", "--param", "interp=cubicle", stdin="0,0\n").stderr
    assert str(raised.value) in expected
    with pytest.raises(ValueError, match="output.width"):
        noisefarm.render_image({"output": {"width": 0}})
    with pytest.raises(ValueError, match="no-such-noise"):
        noisefarm.sample("no-such-noise", np.zeros((1, 3)))
    with pytest.raises(ValueError, match="frames"):
        noisefarm.render({"output": {"path": str(tmp_path / "x.####.exr")}}, frames=[999])
    with pytest.raises(ValueError, match="device"):
        noisefarm.sample("perlin", np.zeros((1, 3)), device="9:9")
    assert os.listdir(tmp_path) == []


def write_job(path, text):
    path.write_text(textwrap.dedent(text))
    return path


def test_a_job_dict_is_the_job_file_with_the_same_toml_values(tmp_path):
    # Lists, nested lists, strings holding commas and quotes, ints, floats and booleans each
    # reach the job as the TOML value they are.
    out = str(tmp_path / 'a,"b".####.exr')
    job = {"output": {"width": 48, "height": 32, "frames": "1-2", "path": out, "derivatives": True},
           "pattern": {"type": "convolution", "velocity": [1, 0.5, 0], "filter": "custom",
                       "weights": [[0, 1, 0], [1, np.float32(4), 1], [0, 1, 0]], "seed": np.int64(3)}}
    toml_path = tmp_path / "job.toml"
    toml_path.write_text(
        "[output]\nwidth = 48\nheight = 32\nframes = \"1-2\"\nderivatives = true\n"
        f"path = {json.dumps(out)}\n"
        "[pattern]\ntype = \"convolution\"\nvelocity = [1.0, 0.5, 0.0]\nfilter = \"custom\"\n"
        "weights = [[0, 1, 0], [1, 4, 1], [0, 1, 0]]\nseed = 3\n")
    from_dict = noisefarm.validate(job)
    from_file = noisefarm.validate(toml_path)
    assert from_dict["hash"] == from_file["hash"]
    assert from_dict["canonical"] == from_file["canonical"]
    assert "velocity = [1, 0.5, 0, 0]" in from_dict["canonical"]
    assert "weights = [[0, 1, 0], [1, 4, 1], [0, 1, 0]]" in from_dict["canonical"]
    assert f"path = {json.dumps(out)}" in from_dict["canonical"]
    hash_line = cli("validate", str(toml_path)).stdout
    assert from_dict["hash"] in hash_line and from_dict["frames"] == [1, 2]
    np.testing.assert_array_equal(noisefarm.render_image(job, frame=2),
                                  noisefarm.render_image(toml_path, frame=2))


def test_a_value_toml_cannot_hold_is_a_value_error_naming_its_key():
    with pytest.raises(ValueError, match=r"pattern\.offset.*NoneType"):
        noisefarm.validate({"pattern": {"offset": [0, None]}})
    with pytest.raises(ValueError, match="output.width"):
        noisefarm.validate({"output": {"width": "wide"}})


def test_points_broadcast_as_numpy_broadcasts():
    rng = np.random.default_rng(2)
    x, y, z = rng.uniform(-9, 9, 7), rng.uniform(-9, 9, 5), rng.uniform(-9, 9)
    grid = noisefarm.sample("perlin", x[None, :], y[:, None], z, seed=4)
    assert grid.shape == (5, 7)
    points = np.stack(np.broadcast_arrays(x[None, :], y[:, None], z), axis=-1)
    assert points.shape == (5, 7, 3)
    np.testing.assert_array_equal(noisefarm.sample("perlin", points, seed=4), grid)
    np.testing.assert_array_equal(noisefarm.sample("perlin", points.reshape(-1, 3), seed=4),
                                  grid.reshape(-1))
    value, gradient = noisefarm.sample("perlin", x[0], y[0], z, seed=4, derivatives=True)
    assert value.shape == () and gradient.shape == (3,) and value == grid[0, 0]
    values, gradients = noisefarm.sample("simplex", points, derivatives=True)
    assert values.shape == (5, 7) and gradients.shape == (5, 7, 3)


def test_coordinates_on_the_first_axis_are_refused_not_read_as_many_dimensions():
    with pytest.raises(ValueError, match=r"last axis.*got 10.*points\.T"):
        noisefarm.sample("perlin", np.zeros((3, 10)))
    with pytest.raises(ValueError, match="2 to 4 coordinate arrays"):
        noisefarm.sample("perlin", 1, 2, 3, 4, 5)


def test_sample_grid_puts_x_on_the_last_axis_at_origin_plus_index_times_spacing():
    grid = noisefarm.sample_grid("value", (4, 6), origin=(1.5, -2.0), spacing=(0.25, 0.5), seed=8)
    assert grid.shape == (4, 6) and grid.dtype == np.float32
    j, i = 3, 5
    expected = noisefarm.sample("value", [[1.5 + i * 0.25, -2.0 + j * 0.5]], seed=8)
    assert grid[j, i] == expected[0]
    volume = noisefarm.sample_grid("perlin", (2, 3, 4), spacing=0.3)
    assert volume.shape == (2, 3, 4)
    assert volume[1, 2, 3] == noisefarm.sample("perlin", [[0.9, 0.6, 0.3]])[0]
    with pytest.raises(ValueError, match="shape"):
        noisefarm.sample_grid("perlin", (0, 3))


def test_a_pattern_samples_as_the_cli_samples_its_job(tmp_path):
    pattern = {"type": "fbm", "octaves": 5, "seed": 12, "noise": {"type": "worley"}}
    job = write_job(tmp_path / "fbm.toml", """
        [pattern]
        type = "fbm"
        octaves = 5
        seed = 12
        dimensions = 2
        [pattern.noise]
        type = "worley"
        """)
    points = np.random.default_rng(3).uniform(-3, 3, size=(50, 2))
    values = noisefarm.sample(pattern, points)
    text = "\n".join(",".join(repr(c) for c in p) for p in points)
    result = cli("sample", "--job", str(job), stdin=text)
    assert result.returncode == 0, result.stderr
    expected = np.array(result.stdout.split(), dtype=np.float32)
    np.testing.assert_array_equal(values, expected)
    np.testing.assert_array_equal(noisefarm.sample(job, points), expected)
    assert "dimensions" not in pattern  # the caller's dict is left as it was
    with pytest.raises(ValueError, match="octaves"):
        noisefarm.sample({"type": "fbm", "octaves": -1}, points)
    with pytest.raises(ValueError, match="parameters go with a noise's name"):
        noisefarm.sample(pattern, points, interp="linear")
    with pytest.raises(ValueError, match="seed"):
        noisefarm.sample(pattern, points, seed=3)


def test_validate_and_schema_say_what_the_cli_says():
    checked = noisefarm.validate({"pattern": {"type": "marble"}, "output": {"frames": "1-5"}})
    line = cli("validate", "--set", "pattern.type=marble", "--set", "output.frames=1-5").stdout
    assert checked["hash"] in line and checked["frames"] == [1, 2, 3, 4, 5]
    assert checked["pattern"] == "marble" and checked["source"] == "<python>"
    sections = noisefarm.schema()
    markdown = cli("schema", "--markdown").stdout
    assert len(sections) == markdown.count("\n## ") + markdown.startswith("## ")
    output = next(s for s in sections if s["table"] == "output")
    width = next(k for k in output["keys"] if k["name"] == "width")
    assert width["type"] == "integer" and width["default"] == 960 and width["min"] == 1
    compression = next(k for k in output["keys"] if k["name"] == "compression")
    assert "zip" in compression["choices"] and compression["default"] == "zip"
    for section in sections:
        for key in section["keys"]:
            assert f"| `{key['name']}` |" in markdown


INTERRUPTED = """
import sys, time
import numpy as np
import noisefarm
call = sys.argv[1]
if call == "render":
    job = {"output": {"width": 320, "height": 180, "frames": "1-2000", "path": sys.argv[2] + "/f.####.exr"},
           "pattern": {"type": "fbm", "octaves": 8}}
    work = lambda: noisefarm.render(job)
else:
    pattern = {"type": "fbm", "octaves": 12, "noise": {"type": "worley"}}
    noisefarm.sample(pattern, np.zeros((1, 3)))  # the program built: a build cannot be stopped
    points = np.random.default_rng(1).uniform(-100, 100, (8_000_000, 3))
    work = lambda: noisefarm.sample(pattern, points)
print("started", flush=True)
try:
    work()
except KeyboardInterrupt:
    print("interrupted", time.monotonic(), flush=True)
    sys.exit(130)
print("finished", flush=True)
"""


@pytest.mark.parametrize("call", ["render", "sample"])
def test_ctrl_c_stops_a_call_within_a_second(tmp_path, call):
    process = subprocess.Popen([sys.executable, "-c", INTERRUPTED, call, str(tmp_path)],
                               stdout=subprocess.PIPE, text=True)
    assert process.stdout.readline().strip() == "started"
    deadline = time.monotonic() + 60
    if call == "render":
        while not any(name.endswith(".exr") for name in os.listdir(tmp_path)):
            assert time.monotonic() < deadline, "no frame was written"
            time.sleep(0.02)
    else:
        time.sleep(1.0)
    sent = time.monotonic()
    process.send_signal(signal.SIGINT)
    output, _ = process.communicate(timeout=30)
    assert process.returncode == 130, output
    stopped = float(output.split()[1])
    assert stopped - sent < 1.0, f"stopped {stopped - sent:.2f} s after Ctrl-C"
    if call == "render":
        names = os.listdir(tmp_path)
        assert 0 < len(names) < 2000
        assert all(re.fullmatch(r"f\.\d{4}\.(exr|png)", name) for name in names), names


def test_every_function_is_documented_and_typed_as_its_stub_says():
    from noisefarm import _core

    assert set(noisefarm.__all__) <= set(dir(noisefarm))
    for name in noisefarm.__all__:
        function = getattr(noisefarm, name)
        assert function.__doc__ and len(function.__doc__) > 60, name
        assert inspect.signature(function).return_annotation is not inspect.Signature.empty, name
    package = os.path.dirname(noisefarm.__file__)
    assert os.path.exists(os.path.join(package, "py.typed"))
    stubs = ast.parse(open(os.path.join(package, "_core.pyi")).read())
    stubbed = {node.name: [a.arg for a in node.args.args + node.args.kwonlyargs]
               for node in stubs.body if isinstance(node, ast.FunctionDef)}
    compiled = {name for name in dir(_core) if not name.startswith("_")}
    assert set(stubbed) == compiled
    for name, arguments in stubbed.items():
        # pybind11 writes each function's signature as the first line of its docstring.
        signature = getattr(_core, name).__doc__.splitlines()[0]
        assert re.findall(r"(\w+): ", signature) == arguments, (name, signature)
