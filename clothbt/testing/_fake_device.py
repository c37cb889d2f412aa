"""What every fake shares: a clock to integrate on, and a link that can go silent."""

from __future__ import annotations

from clothbt.adapters import Clock
from clothbt.adapters.hardware import DeviceTimeoutError


class FakeDevice:
    """A device reached over a link with a reply timeout.

    `disconnect()` makes every later call wait `reply_timeout_s` on the clock and raise
    `DeviceTimeoutError`, as a real adapter must when its device stops answering.
    """

    def __init__(self, clock: Clock, name: str, reply_timeout_s: float = 0.2):
        if reply_timeout_s <= 0.0:
            raise ValueError(f"reply_timeout_s must be > 0 s (got {reply_timeout_s})")
        self.clock = clock
        self.name = name
        self.reply_timeout_s = float(reply_timeout_s)
        self._connected = True

    def disconnect(self) -> None:
        """From now on the device does not answer."""
        self._connected = False

    def reconnect(self) -> None:
        self._connected = True

    @property
    def connected(self) -> bool:
        return self._connected

    def _ask(self, call: str) -> float:
        """Reach the device for `call`; return the clock time (s) of its answer."""
        if not self._connected:
            self.clock.sleep(self.reply_timeout_s)
            raise DeviceTimeoutError(
                f"{self.name}: no reply to {call} within {self.reply_timeout_s:g} s "
                "(device disconnected)"
            )
        return self.clock.now()
