"""The Clock contract: time in seconds that never runs backwards, and sleep that lets it pass."""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, ClassVar

from clothbt.adapters import Clock

from ._contract import Contract, ContractReport, expect, factory_name


@dataclass
class ClockContract(Contract[Clock]):
    """Checks a `clothbt.adapters.Clock`: `now()` never decreases; `sleep(s)` lets at least
    `s` seconds pass, and not much more than `slack_s` beyond (a wall clock oversleeps a
    little; a simulated one steps by whole physics steps)."""

    make_clock: Callable[[], Clock]
    sleep_s: float = 0.05
    slack_s: float = 0.05

    CLAUSES: ClassVar[tuple[str, ...]] = ("now_never_decreases", "sleep_lets_time_pass")

    def _make(self) -> Clock:
        return self.make_clock()

    def _label(self) -> str:
        return f"Clock from {factory_name(self.make_clock)}"

    def _clause_now_never_decreases(self, clock: Clock) -> None:
        readings = [clock.now() for _ in range(100)]
        expect(all(isinstance(t, float) for t in readings), "now() must return float seconds")
        drops = [b - a for a, b in itertools.pairwise(readings) if b < a]
        expect(not drops, f"now() went backwards by {-min(drops or [0.0]):.3g} s")

    def _clause_sleep_lets_time_pass(self, clock: Clock) -> None:
        start = clock.now()
        clock.sleep(self.sleep_s)
        passed = clock.now() - start
        expect(passed >= self.sleep_s - 1e-9, f"sleep({self.sleep_s:g}) let {passed:.4g} s pass")
        expect(
            passed <= self.sleep_s + self.slack_s,
            f"sleep({self.sleep_s:g}) let {passed:.4g} s pass, more than {self.slack_s:g} s late",
        )


def check_clock(make_clock: Callable[[], Clock], **options: Any) -> ContractReport:
    """Run every Clock clause; raise `ContractViolation` listing the failures."""
    return ClockContract(make_clock, **options).check()
