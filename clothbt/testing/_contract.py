"""The machinery shared by the contract checks: clauses, results, reports, bounded calls.

A contract is a list of named clauses. Each clause gets a fresh adapter from the factory
(or the same one again: clauses leave it stopped), drives it through the Protocol on the
given clock, and either passes, fails with a message saying what was measured and what
was expected, or is skipped (e.g. no way to make the device unresponsive was given).
"""

from __future__ import annotations

import sys
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, ClassVar, Generic, TypeVar

from clothbt.adapters import AdapterError
from clothbt.errors import ClothbtError

AdapterT = TypeVar("AdapterT")

#: What a clear refusal of a bad command looks like: a ValueError (bad argument) or an
#: AdapterError (the adapter's own error), with a message.
REFUSAL_ERRORS: tuple[type[BaseException], ...] = (ValueError, TypeError, AdapterError)
#: What a reported timeout looks like.
TIMEOUT_ERRORS: tuple[type[BaseException], ...] = (TimeoutError, AdapterError)


class ClauseFailed(ClothbtError):
    """Raised inside a clause: the adapter broke the contract."""


class ClauseSkipped(ClothbtError):
    """Raised inside a clause: it does not apply to this adapter or setup."""


@dataclass(frozen=True)
class ClauseResult:
    clause: str
    outcome: str  # "passed", "failed" or "skipped"
    message: str = ""

    def __str__(self) -> str:
        text = f"{self.outcome.upper():7} {self.clause}"
        return f"{text}: {self.message}" if self.message else text


@dataclass
class ContractReport:
    """The outcome of every clause run against one adapter."""

    adapter: str
    results: list[ClauseResult] = field(default_factory=list)

    @property
    def failures(self) -> list[ClauseResult]:
        return [r for r in self.results if r.outcome == "failed"]

    @property
    def passed(self) -> bool:
        return not self.failures

    def outcome_of(self, clause: str) -> str:
        return next(r.outcome for r in self.results if r.clause == clause)

    def __str__(self) -> str:
        lines = [f"contract of {self.adapter}:"] + [f"  {r}" for r in self.results]
        return "\n".join(lines)


class ContractViolation(ClothbtError, AssertionError):
    """An adapter failed one or more clauses; the message lists each with its reason."""

    def __init__(self, report: ContractReport):
        self.report = report
        failed = "\n".join(f"  {r.clause}: {r.message}" for r in report.failures)
        count = len(report.failures)
        super().__init__(f"{report.adapter} breaks {count} clause(s) of its contract:\n{failed}")


Clause = Callable[[Any], None]


class Contract(Generic[AdapterT]):
    """Base of the per-Protocol contracts. Subclasses list their clauses in `CLAUSES` and
    implement each as `_clause_<name>(adapter)`."""

    CLAUSES: ClassVar[tuple[str, ...]] = ()

    def _make(self) -> AdapterT:  # pragma: no cover - overridden
        raise NotImplementedError

    def _label(self) -> str:  # pragma: no cover - overridden
        raise NotImplementedError

    def clause_names(self) -> list[str]:
        """For `pytest.mark.parametrize("clause", contract.clause_names())`."""
        return list(self.CLAUSES)

    def run(self, clauses: list[str] | None = None) -> ContractReport:
        """Run the clauses (all by default) and return the report; never raises for a
        broken adapter."""
        names = self.clause_names() if clauses is None else clauses
        report = ContractReport(self._label())
        for name in names:
            if name not in self.CLAUSES:
                raise ValueError(f"no clause '{name}'; clauses are {', '.join(self.CLAUSES)}")
            report.results.append(self._run_one(name))
        return report

    def check(self, clause: str | None = None) -> ContractReport:
        """Run one clause (or all) and raise `ContractViolation` on a failure. Under
        pytest, a single skipped clause calls `pytest.skip` with its reason."""
        report = self.run(None if clause is None else [clause])
        if not report.passed:
            raise ContractViolation(report)
        if clause is not None and report.results[0].outcome == "skipped":
            pytest = sys.modules.get("pytest")
            if pytest is not None:
                pytest.skip(report.results[0].message)
        return report

    def pytest_tests(self) -> Callable[[str], None]:
        """A test function parametrised over the clauses, one pytest test per clause::

        test_my_base = MobileBaseContract(make_base, clock, limits).pytest_tests()
        """
        import pytest

        @pytest.mark.parametrize("clause", self.clause_names())
        def test_contract_clause(clause: str) -> None:
            self.check(clause)

        return test_contract_clause

    def _run_one(self, name: str) -> ClauseResult:
        try:
            adapter = self._make()
        except Exception as exc:
            return ClauseResult(name, "failed", f"the factory raised {_describe(exc)}")
        try:
            getattr(self, f"_clause_{name}")(adapter)
        except ClauseFailed as exc:
            return ClauseResult(name, "failed", str(exc))
        except ClauseSkipped as exc:
            return ClauseResult(name, "skipped", str(exc))
        except Exception as exc:
            return ClauseResult(name, "failed", f"unexpected {_describe(exc)}")
        return ClauseResult(name, "passed")


def factory_name(factory: Callable[[], Any]) -> str:
    return str(getattr(factory, "__qualname__", factory))


def _describe(exc: BaseException) -> str:
    return f"{type(exc).__name__}: {exc}"


def expect(condition: bool, message: str) -> None:
    if not condition:
        raise ClauseFailed(message)


def expect_refused_or(call: Callable[[], Any], what: str) -> bool:
    """Run a bad command. True if it was refused with a clear error (a REFUSAL_ERRORS
    exception with a message), False if it was accepted; anything else fails."""
    try:
        call()
    except REFUSAL_ERRORS as exc:
        expect(bool(str(exc).strip()), f"{what} was refused with an empty {type(exc).__name__}")
        return True
    except Exception as exc:
        raise ClauseFailed(
            f"{what} raised {_describe(exc)}; refuse bad commands with ValueError or an "
            "AdapterError subclass"
        ) from None
    return False


def expect_timeout_reported(
    call: Callable[[], Any],
    what: str,
    limit_s: float,
    accept_value: Callable[[Any], bool] | None = None,
) -> None:
    """`call` talks to a device that does not answer: it must raise a TIMEOUT_ERRORS
    exception within `limit_s` of wall time (run in a thread so a hang cannot block), or
    return a value `accept_value` accepts."""
    outcome: dict[str, Any] = {}

    def target() -> None:
        try:
            outcome["value"] = call()
        except BaseException as exc:
            outcome["error"] = exc

    worker = threading.Thread(target=target, name=f"contract {what}", daemon=True)
    start = time.monotonic()
    worker.start()
    worker.join(limit_s)
    elapsed = time.monotonic() - start
    if worker.is_alive():
        raise ClauseFailed(
            f"{what} did not return within {limit_s:g} s on an unresponsive device; it must "
            "give up after its reply timeout and raise a TimeoutError (e.g. "
            "clothbt.adapters.hardware.DeviceTimeoutError)"
        )
    error = outcome.get("error")
    if error is None and accept_value is not None and accept_value(outcome.get("value")):
        return
    if error is None:
        raise ClauseFailed(
            f"{what} returned {outcome.get('value')!r} after {elapsed:.3g} s on an unresponsive "
            "device instead of raising a TimeoutError naming the device"
        )
    if not isinstance(error, TIMEOUT_ERRORS):
        raise ClauseFailed(
            f"{what} on an unresponsive device raised {_describe(error)}; raise a TimeoutError "
            "or AdapterError subclass (e.g. clothbt.adapters.hardware.DeviceTimeoutError)"
        )
    expect(bool(str(error).strip()), f"{what} reported the timeout with an empty message")


def wait_until(clock: Any, predicate: Callable[[], bool], timeout_s: float, step_s: float) -> bool:
    """Sleep on `clock` in `step_s` steps until `predicate()` or `timeout_s` passed."""
    deadline = clock.now() + timeout_s
    while not predicate():
        if clock.now() >= deadline:
            return False
        clock.sleep(step_s)
    return True
