"""One exception root: every error class clothbt defines derives from
`clothbt.errors.ClothbtError` (the engine's, the configuration's, the adapters' ...)."""

from __future__ import annotations

import importlib
import inspect
import pkgutil

import pytest

import clothbt
from clothbt.errors import ClothbtError

# Signals that must pass through `except Exception` (like KeyboardInterrupt). Private
# classes (`_Name`: helpers that never leave their module) are not checked.
EXEMPT = {
    "clothbt.runner._stops.RunStopped",
    "clothbt.sweep._isolation.RunTimedOut",
    "clothbt.bt._files.FileProblem",  # internal to the engine: always turned into a TreeLoadError
}


def error_classes() -> dict[str, type[BaseException]]:
    found = {}
    for info in pkgutil.walk_packages(clothbt.__path__, "clothbt."):
        if info.name.endswith("__main__"):
            continue
        module = importlib.import_module(info.name)
        for name, obj in vars(module).items():
            if (inspect.isclass(obj) and issubclass(obj, BaseException)
                    and obj.__module__ == info.name):  # fmt: skip
                found[f"{info.name}.{name}"] = obj
    return found


def test_every_clothbt_error_has_the_one_root():
    classes = error_classes()
    assert len(classes) > 20
    outside = [name for name, cls in classes.items()
               if not issubclass(cls, ClothbtError) and name not in EXEMPT
               and not name.rpartition(".")[2].startswith("_")]  # fmt: skip
    assert outside == [], "derive these from clothbt.errors.ClothbtError"


@pytest.mark.parametrize(
    "module, name",
    [("clothbt.bt", "BehaviorTreeError"), ("clothbt.config", "ConfigError"),
     ("clothbt.control", "ControlError"), ("clothbt.adapters", "AdapterError"),
     ("clothbt.perception", "PerceptionError"), ("clothbt.task", "TaskError"),
     ("clothbt.runner", "RunSetupError"), ("clothbt.testing", "ContractViolation"),
     ("clothbt.adapters.hardware", "DeviceTimeoutError"),
     ("clothbt.adapters.sim", "SimulationError")],
)  # fmt: skip
def test_each_layer_root_is_a_clothbt_error(module, name):
    assert issubclass(getattr(importlib.import_module(module), name), ClothbtError)


def test_the_root_catches_a_real_error_and_keeps_python_s_own_apart():
    from clothbt.bt import BehaviorTreeFactory
    from clothbt.testing import ContractViolation

    with pytest.raises(ClothbtError, match="line"):
        BehaviorTreeFactory().create_tree_from_text('<root BTCPP_format="4"><Nope/></root>')
    assert not issubclass(ValueError, ClothbtError)
    assert issubclass(ContractViolation, AssertionError)  # pytest shows it as a failure
