"""Model-free deformation control (the paper's eqs. 6-7) and its table-barrier safe variant."""

from __future__ import annotations

from .broyden import BroydenJacobian, identity_per_feature
from .controller import DeformationController, damped_pseudo_inverse, saturate
from .rigidity import diminishing_rigidity
from .stagnation import StagnationDetector
from .table_barrier import BarrierCommand, TableBarrierDeformationController

__all__ = [
    "BarrierCommand",
    "BroydenJacobian",
    "DeformationController",
    "StagnationDetector",
    "TableBarrierDeformationController",
    "damped_pseudo_inverse",
    "diminishing_rigidity",
    "identity_per_feature",
    "saturate",
]
