# SPDX-License-Identifier: Apache-2.0
"""noisefarm: procedural noise and turbulence on every OpenCL device.

Sample noises and whole patterns at NumPy arrays of points, render frames as arrays or whole
jobs to their EXR files, and check jobs, from Python pipelines (Houdini, Nuke, Blender)::

    import numpy as np, noisefarm

    noisefarm.sample("perlin", [[0.5, 1.25, 3.0]], seed=7)         # one 3D point
    x, y = np.meshgrid(np.linspace(0, 8, 512), np.linspace(0, 8, 512))
    noisefarm.sample("simplex", x, y)                               # (512, 512), broadcast
    noisefarm.sample_grid({"type": "fbm", "octaves": 6}, (256, 256), spacing=1 / 64)
    noisefarm.render_image({"pattern": {"type": "marble"}}, frame=1)  # (h, w, 4) float32
    noisefarm.render("fire.toml", progress=lambda frame, done, total: print(done, total))

A job is a job file's path or a dict of its tables, e.g. ``{"output": {"width": 640},
"pattern": {"type": "fbm", "velocity": [1, 0, 0]}}``, over the built-in default job (over the
schema's defaults alone when it sets ``pattern.type``), as ``noisefarm render --set`` makes it.
Bad input raises ValueError with the message the command line prints; device and file failures
raise RuntimeError; Ctrl-C stops every call within a second.
"""
from __future__ import annotations

import os
from typing import Any, Callable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import _core

__all__ = ["devices", "sample", "sample_grid", "render_image", "render", "validate", "schema"]
__version__: str = _core.__version__

Job = Union[str, "os.PathLike[str]", Mapping[str, Any], None]
Noise = Union[str, Mapping[str, Any], "os.PathLike[str]"]
Samples = Union[np.ndarray, Tuple[np.ndarray, np.ndarray]]


def devices() -> list[dict[str, Any]]:
    """The OpenCL devices, as ``noisefarm devices --json`` lists them: id, name, platform,
    compute units, memory."""
    return _core.devices()


def sample(noise: Noise, *coordinates: npt.ArrayLike, seed: int = 0, derivatives: bool = False,
           time: float = 0.0, device: Optional[str] = None, **params: Any) -> Samples:
    """Evaluates a noise or a pattern at points.

    ``noise`` is a noise's name (``"perlin"``, ``"worley"``; its parameters as keyword
    arguments, as ``noisefarm sample --param`` takes them), a dict of ``[pattern]`` keys (any
    pattern a job can hold: fractals, warps, materials; ``{"type": "fbm", "octaves": 6}``), or a
    job file's path (its pattern). Names are sampled in noise space; patterns in the job's
    space, at ``time`` seconds, their ``dimensions`` those of the points.

    The points are either one array whose last axis holds the coordinates (shape ``(..., d)``,
    d from 1 to 4; a 1-D array is 1D points), or one array per coordinate (``x, y[, z[, w]]``),
    broadcast together as NumPy broadcasts. The values have the points' shape, float32; with
    ``derivatives=True`` the analytic gradients come too, shape ``(..., d)``::

        sample("perlin", points)                  # points (n, 3) -> (n,)
        sample("perlin", x[None, :], y[:, None])  # a grid by broadcasting -> (ny, nx)
        values, gradients = sample("simplex", 0.5, 2.0, derivatives=True)
    """
    arrays = [np.asarray(c, dtype=np.float64) for c in coordinates]
    if len(arrays) == 1:
        points = arrays[0]
        if points.ndim == 0:
            raise ValueError("points: a single number is a 1D point: pass [x], or x, y, ... for more")
        if points.ndim == 1:
            points = points[:, None]
        dims = points.shape[-1]
        if not 1 <= dims <= 4:
            raise ValueError(
                f"points: the last axis holds a point's coordinates (1 to 4), got {dims}; "
                "pass points.T for an array of shape (dimensions, n), or x, y, ... separately")
        shape = points.shape[:-1]
    elif 2 <= len(arrays) <= 4:
        broadcast = np.broadcast_arrays(*arrays)
        shape = broadcast[0].shape
        dims = len(arrays)
        points = np.stack(broadcast, axis=-1)
    else:
        raise ValueError(f"points: one array of points, or 2 to 4 coordinate arrays; got {len(arrays)}")
    flat = np.ascontiguousarray(points.reshape(-1, dims))
    if not isinstance(noise, (str, Mapping)):
        noise = os.fspath(noise)
    values, gradients = _core.sample(noise, flat, seed=seed, derivatives=derivatives, time=time,
                                     device=device, params=params)
    values = values.reshape(shape)
    if not derivatives:
        return values
    return values, gradients.reshape(shape + (dims,))


def sample_grid(noise: Noise, shape: Sequence[int], *,
                origin: Union[float, Sequence[float]] = 0.0,
                spacing: Union[float, Sequence[float]] = 1.0, **kwargs: Any) -> Samples:
    """Evaluates a noise or pattern (as :func:`sample` takes it) on a regular grid.

    ``shape`` is the result's shape in NumPy's order, as images lay it out: ``(ny, nx)``,
    ``(nz, ny, nx)`` or ``(nw, nz, ny, nx)``; its last axis is x. ``origin`` and ``spacing``
    are the grid's first point and its steps in coordinate order ``(x, y, ...)``, or one number
    for every axis: element ``[j, i]`` of a 2D grid is at ``(origin_x + i * spacing_x,
    origin_y + j * spacing_y)``. Other keyword arguments go to :func:`sample`::

        sample_grid("perlin", (1080, 1920), spacing=1 / 64)   # features of 64 pixels
    """
    shape = tuple(int(n) for n in shape)
    dims = len(shape)
    if not 1 <= dims <= 4 or min(shape) < 1:
        raise ValueError(f"shape: 1 to 4 sizes of at least 1, got {shape}")
    origins = np.broadcast_to(np.asarray(origin, dtype=np.float64), (dims,))
    spacings = np.broadcast_to(np.asarray(spacing, dtype=np.float64), (dims,))
    # Coordinate k (x, y, ...) runs along array axis dims - 1 - k.
    axes = [origins[k] + spacings[k] * np.arange(shape[dims - 1 - k]) for k in range(dims)]
    grids = np.meshgrid(*reversed(axes), indexing="ij")
    return sample(noise, *reversed(grids), **kwargs)


def render_image(job: Job = None, *, frame: int = 1, overrides: Sequence[str] = (),
                 device: Optional[str] = None) -> np.ndarray:
    """Renders one frame of ``job`` without writing anything: a ``(height, width, 4)`` float32
    array of premultiplied linear RGBA (Rec. 709 primaries, as rendered: ``output.colorspace``
    converts the files only), row 0 at the top. ``overrides``:
    ``"table.key=value"`` texts, as ``--set`` takes them; ``device``: an id from
    :func:`devices` (default: the first)."""
    return _core.render_image(job, frame=frame, overrides=list(overrides), device=device)


def render(job: Job = None, *, frames: Optional[Sequence[int]] = None,
           progress: Optional[Callable[[int, int, int], Any]] = None,
           overrides: Sequence[str] = ()) -> dict[str, Any]:
    """Renders the job's frames (or those of ``frames``) to its files on every device, as
    ``noisefarm render`` does, calling ``progress(frame, done, total)`` after each frame (an
    exception it raises stops the render and is raised). Returns the run's statistics, as
    ``noisefarm render --stats FILE`` writes them."""
    return _core.render(job, frames=None if frames is None else list(frames), progress=progress,
                        overrides=list(overrides))


def validate(job: Job = None, *, overrides: Sequence[str] = ()) -> dict[str, Any]:
    """Checks a job completely without a device or a file, as ``noisefarm validate`` does, and
    returns what it resolved: ``source``, ``hash`` (the job's identity), ``frames``, ``width``,
    ``height``, ``pattern`` (the root's type) and ``canonical`` (every key resolved, as TOML).
    Raises ValueError naming the key and its allowed values."""
    return _core.validate(job, overrides=list(overrides))


def schema() -> list[dict[str, Any]]:
    """Every job key, section by section as ``noisefarm schema`` lists them: each section a
    dict of ``table``, ``title`` and ``keys``, each key a dict of ``name``, ``type``,
    ``default``, ``required``, ``min``, ``max``, ``choices``, ``allowed`` and ``summary``."""
    return _core.schema()
