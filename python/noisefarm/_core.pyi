# SPDX-License-Identifier: Apache-2.0
# Types of noisefarm._core, the compiled half of the package (python/core_module.cpp); the
# documented API is noisefarm/__init__.py, which calls these.
from typing import Any, Callable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

__version__: str

def devices() -> list[dict[str, Any]]: ...
def sample(what: Union[str, Mapping[str, Any]], points: np.ndarray, *, seed: int,
           derivatives: bool, time: float, device: Optional[str],
           params: Mapping[str, Any]) -> Tuple[np.ndarray, Optional[np.ndarray]]: ...
def render_image(job: Any, *, frame: int, overrides: Sequence[str],
                 device: Optional[str]) -> np.ndarray: ...
def render(job: Any, *, frames: Optional[Sequence[int]],
           progress: Optional[Callable[[int, int, int], Any]],
           overrides: Sequence[str]) -> dict[str, Any]: ...
def validate(job: Any, *, overrides: Sequence[str]) -> dict[str, Any]: ...
def schema() -> list[dict[str, Any]]: ...
