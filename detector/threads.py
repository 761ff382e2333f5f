"""The threads one detector frame runs on.

A frame is too small to share out across cores: torch's intra-op pool and the BLAS pools
numpy and scipy call (OpenBLAS, MKL) default to one thread per core, which cost CLS-POINTS
a fifth of its rate alone and more beside a busy process per core (``fleetsim bench
detector-speed``: ``fleet_loaded_ratio``). :func:`torch_threads` sets both for the length
of a frame; the online detectors run every frame inside it (their ``torch_threads``
attribute, default 1).
"""
from __future__ import annotations

from contextlib import contextmanager

_BLAS = None        # threadpoolctl's controller of the loaded BLAS pools, made on first use
_ACTIVE: list[int] = []   # the limits of the blocks now open (nested frames set nothing again)


@contextmanager
def torch_threads(n: int | None):
    """torch's intra-op threads and the BLAS pools (through threadpoolctl) at ``n`` inside
    the block; None leaves both as they are."""
    global _BLAS
    if n is None or (_ACTIVE and _ACTIVE[-1] == n):
        yield
        return
    import torch
    if _BLAS is None:
        from threadpoolctl import ThreadpoolController
        _BLAS = ThreadpoolController()
    before = torch.get_num_threads()
    if n != before:
        torch.set_num_threads(n)
    _ACTIVE.append(n)
    try:
        with _BLAS.limit(limits=n, user_api="blas"):
            yield
    finally:
        _ACTIVE.pop()
        if n != before:
            torch.set_num_threads(before)
