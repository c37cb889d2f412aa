"""Success rates with Wilson score intervals, and time quantiles."""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable, Sequence
from typing import Any

from ._record import reason_group

Z_95 = 1.959963984540054  # two-sided 95 % normal quantile


def wilson_interval(successes: int, trials: int, z: float = Z_95) -> tuple[float, float]:
    """The Wilson score interval of a binomial proportion (Wilson 1927): unlike the normal
    approximation it stays inside [0, 1] and is not empty at 0 or n successes."""
    if trials <= 0:
        return (0.0, 1.0)
    p = successes / trials
    denominator = 1.0 + z * z / trials
    centre = (p + z * z / (2 * trials)) / denominator
    half = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / denominator
    low = 0.0 if successes == 0 else max(0.0, centre - half)  # exact at the ends
    high = 1.0 if successes == trials else min(1.0, centre + half)
    return (low, high)


def quantile(values: Sequence[float], q: float) -> float | None:
    """Linear interpolation between order statistics (numpy's default)."""
    ordered = sorted(values)
    if not ordered:
        return None
    position = q * (len(ordered) - 1)
    low = math.floor(position)
    high = min(low + 1, len(ordered) - 1)
    return ordered[low] + (ordered[high] - ordered[low]) * (position - low)


def success_rate(records: Sequence[dict[str, Any]]) -> dict[str, Any]:
    n = len(records)
    k = sum(1 for r in records if r.get("success"))
    low, high = wilson_interval(k, n)
    return {
        "runs": n,
        "successes": k,
        "rate": round(k / n, 4) if n else None,
        "wilson95": [round(low, 4), round(high, 4)],
    }


def time_stats(records: Sequence[dict[str, Any]], key: str) -> dict[str, Any]:
    values = [float(r[key]) for r in records if isinstance(r.get(key), (int, float))]
    median, p90 = quantile(values, 0.5), quantile(values, 0.9)
    return {
        "n": len(values),
        "median": None if median is None else round(median, 3),
        "p90": None if p90 is None else round(p90, 3),
    }


def grouped(records: Iterable[dict[str, Any]], key: str) -> dict[str, list[dict[str, Any]]]:
    groups: dict[str, list[dict[str, Any]]] = {}
    for record in records:
        groups.setdefault(str(record.get(key) or "-"), []).append(record)
    return dict(sorted(groups.items()))


def failure_counts(records: Iterable[dict[str, Any]]) -> list[dict[str, Any]]:
    counts = Counter(
        (r.get("status"), r.get("error_kind"), reason_group(r.get("failure_reason")))
        for r in records
        if not r.get("success")
    )
    return [
        {"status": s, "error_kind": k, "reason": reason, "count": n}
        for (s, k, reason), n in counts.most_common()
    ]
