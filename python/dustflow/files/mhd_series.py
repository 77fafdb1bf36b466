"""A gas-density snapshot series in memory (or read on demand), interpolated in time."""
from __future__ import annotations

import numpy as np


class MHDSeries:
    """A gas-density snapshot series (or a single static snapshot).

    ``X``, ``Z``: 2-D cylindrical coordinates [R*] of the grid nodes;
    ``times``: snapshot times [d] (a single 0 for a static field);
    ``density``: array (time, ...grid) in kg m-3, or a function n -> snapshot n
    (read on demand); ``tau``: the same, or None.
    :meth:`at` interpolates linearly in time (P3 eqs. 11-12).
    """

    def __init__(self, path, X, Z, times, density, tau, cylindrical=False, notes=()):
        self.path, self.X, self.Z, self.cylindrical = path, X, Z, cylindrical
        self.times, self.density, self.tau = np.asarray(times, float), density, tau
        self.notes = list(notes)
        self._cache = {}

    def _snap(self, arr, n):
        if not callable(arr):
            return arr[n]
        key = (id(arr), n)
        if key not in self._cache:
            if len(self._cache) > 8:
                self._cache.pop(next(iter(self._cache)))
            self._cache[key] = arr(n)
        return self._cache[key]

    def _interp(self, arr, t):
        if arr is None:
            return None
        if len(self.times) == 1:
            return self._snap(arr, 0)
        t = min(max(t, self.times[0]), self.times[-1])
        n = int(np.clip(np.searchsorted(self.times, t, side="right") - 1, 0, len(self.times) - 2))
        dt = (t - self.times[n]) / (self.times[n + 1] - self.times[n])
        if dt <= 0.0:
            return self._snap(arr, n)
        return self._snap(arr, n) * (1.0 - dt) + self._snap(arr, n + 1) * dt

    def at(self, t):
        """(log10 gas density [kg m-3], tau or None) at time t [d]."""
        d = self._interp(self.density, t)
        with np.errstate(divide="ignore", invalid="ignore"):
            logd = np.where(d > 0, np.log10(d), np.nan)
        return logd, self._interp(self.tau, t)
