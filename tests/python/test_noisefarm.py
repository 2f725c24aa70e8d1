# SPDX-License-Identifier: Apache-2.0
"""The noisefarm Python module against the CLI: the same samples, the same pixels as the EXR it
writes, and the same errors as ValueError. Run by CTest with the module on PYTHONPATH and the CLI
in $NOISEFARM_EXECUTABLE."""
import os
import subprocess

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
    assert noisefarm.__version__ == cli("--version").stdout.strip()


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
