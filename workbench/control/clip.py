"""``clip(x, lower, upper, out=...)``: numpy's clip loop without `np.clip`'s Python
wrapper (about 0.3 µs a call less, several calls a control cycle): max then min in
one call, the same values bit for bit (NaN and signed zeros included) but in place on
a one-element array, whose signed zeros differ (numpy 2.4.6): use it into another
array, or on more than one element. It is a name of numpy's private ``_core``; numpy
is pinned, and another numpy gets `np.clip`."""

from __future__ import annotations

try:
    from numpy._core.umath import clip
except ImportError:  # pragma: no cover - another numpy: its clip (the same loop)
    from numpy import clip

__all__ = ["clip"]
