"""Seed lists as the command lines take them (``fleetsim eval``, ``fleetsim coop``, the
diagnostics): one parser, so every ``--seeds`` reads alike."""
from __future__ import annotations

import argparse

from fleetsim.core.errors import UsageError


class SeedsError(UsageError, argparse.ArgumentTypeError):
    """A seed list that does not parse: a usage error, which argparse also prints verbatim when
    :func:`parse_seeds` is an argument's ``type``."""


def parse_seeds(text: str) -> list[int]:
    """``"0,1,5"`` or ranges ``"0-19"`` (inclusive), or both: ``"0-3,7"``; :class:`SeedsError`
    for anything else."""
    seeds = []
    try:
        for part in (p.strip() for p in text.split(",") if p.strip()):
            lo, sep, hi = part.partition("-")
            seeds += list(range(int(lo), int(hi) + 1)) if sep and lo else [int(part)]
    except ValueError:
        raise SeedsError(f"seeds must look like 0,1,2 or 0-19, got {text!r}") from None
    if not seeds or len(set(seeds)) != len(seeds) or min(seeds) < 0:
        raise SeedsError(f"seeds must be distinct integers >= 0, got {text!r}")
    return seeds
