"""Type stubs of the coresim package (the native module ``coresim._coresim``)."""

from os import PathLike
from typing import Any, Dict, List, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

_Path = Union[str, PathLike[str]]
_Set = Mapping[str, Union[str, float, int, bool]]
_Vec3 = Sequence[float]

class Sim:
    """A scenario being simulated, tick by tick (prepared as ``coresim run`` prepares it)."""

    @staticmethod
    def load(path: _Path, set: Optional[_Set] = None) -> "Sim":
        """Reads, edits (``set``: field paths as ``--set PATH=VALUE``), compiles and settles a scenario.

        Raises ValueError naming the file and the field for a bad scenario or edit."""
    def step(self, n: int = 1) -> None:
        """Advances ``n`` ticks with the GIL released. RuntimeError on a refused load or divergence."""
    def snapshot(self) -> Dict[str, Any]:
        """The last tick: ``tick``, ``time_s`` and numpy arrays (``wheel_grf_n``: wheels x 3, N, world;
        ``body_positions_m``, ``body_quaternions_wxyz``, ``joint_positions_rad``, ``joint_rates_radps``,
        ``tool_force_n``, ``tool_torque_nm``, ...; see docs/python.md)."""
    def events(self) -> Dict[str, Optional[Dict[str, Any]]]:
        """First ``breakaway``, ``slip`` and ``tip``: None or {tick, time_s, wheel, applied_force_n}."""
    def apply(self, point: str, force: _Vec3, torque: _Vec3 = (0.0, 0.0, 0.0)) -> None:
        """Holds a force (N) and torque (N·m), world frame, at ``tool``, ``chassis`` or a wheel name,
        every tick until set again; zeros remove it."""
    def run(self, duration: float) -> Dict[str, Union[npt.NDArray[np.float64], npt.NDArray[np.uint64], List[str]]]:
        """Steps ``duration`` s; every tick's row of ``coresim run --record``'s CSV, as columns."""
    @property
    def tick(self) -> int:
        """Ticks taken since the settled start."""
    @property
    def dt_s(self) -> float:
        """The tick's length, s."""
    @property
    def mass_kg(self) -> float:
        """The rover's total mass, kg."""
    @property
    def weight_n(self) -> float:
        """The rover's weight, N."""
    @property
    def wheel_names(self) -> List[str]: ...
    @property
    def joint_names(self) -> List[str]: ...
    @property
    def suspension_names(self) -> List[str]: ...
    @property
    def body_names(self) -> List[str]: ...

def sweep(
    scenario: _Path = "assets/scenarios/rocky8_flat.ron",
    mu: Sequence[float] = (0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8),
    direction: _Vec3 = (-1.0, 0.0, 0.0),
    iterations: int = 10,
    threads: Optional[int] = None,
    set: Optional[_Set] = None,
) -> List[Dict[str, Any]]:
    """The slip boundary (``coresim sweep``): one record per mu (``mu``, ``slip_force_n``,
    ``resolution_n``, ``failure``, ``quasi_static_n``, ``mu_weight_n``; or ``mu`` and ``error``)."""

def min_mass(
    scenario: _Path, max: float = 400.0, resolution: float = 0.5, set: Optional[_Set] = None
) -> Dict[str, Any]:
    """The lightest rover that cores (``coresim min-mass``): ``mass_kg``, ``resolution_kg``,
    ``failure_below``, ``lightest_holds``."""

def study(
    plan: _Path, out: Optional[_Path] = None, threads: Optional[int] = None, set: Optional[_Set] = None
) -> List[Dict[str, Any]]:
    """A design study (``coresim study``) into ``out``: one record per point (``index``, factors,
    responses, ``errors``)."""
