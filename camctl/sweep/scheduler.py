"""The Dask scheduler address a sweep is given (``sweep.scheduler``), checked at load.

Parsed with the standard library: validating a configuration imports no Dask.
"""

from __future__ import annotations

from urllib.parse import urlsplit

from camctl.errors import ConfigError

SCHEMES = ("tcp", "tls", "ucx", "ws", "wss")
"""Dask's network schemes (``distributed.comm``; ``ucx`` needs distributed-ucxx).

Its ``inproc`` is left out: it names a scheduler inside the same process, which a sweep never
has.
"""
FORM = (
    f"give tcp://host:port, e.g. tcp://head:8786 (or another Dask scheme: {', '.join(SCHEMES[1:])})"
)


def check_scheduler(executor: str, address: str) -> None:
    """Refuse a scheduler address that Dask could not connect to, or one that would be ignored.

    Args:
        executor: ``sweep.executor``.
        address: ``sweep.scheduler``; empty starts a LocalCluster.

    Raises:
        ConfigError: An address given with ``sweep.executor=local``, or one that is not
            ``scheme://host:port`` with a Dask scheme and a port in 1..65535.
    """
    if not address:
        return
    if executor != "dask":
        raise ConfigError(
            "sweep.scheduler",
            f"is for sweep.executor=dask (--executor dask), got sweep.executor={executor}",
        )
    problem = _problem(address)
    if problem:
        raise ConfigError("sweep.scheduler", f"{problem} in '{address}'; {FORM}")


def _problem(address: str) -> str:
    """What is wrong with a scheduler address, or '' if it is ``scheme://host:port``."""
    scheme, sep, _ = address.partition("://")
    if not sep:
        return "no scheme"
    if scheme not in SCHEMES:  # as Dask reads it: case matters
        return f"scheme '{scheme}' is not a Dask network scheme"
    try:
        parts = urlsplit(address)
    except ValueError:  # an unclosed [IPv6 bracket
        return "a host that does not parse"
    if parts.path or parts.query or parts.fragment or parts.username or parts.password:
        return "more than host:port"
    if not parts.hostname:
        return "no host"
    try:
        port = parts.port
    except ValueError:  # not a number, or outside 0..65535
        port = 0
    if port is None:
        return "no port"
    return "" if port > 0 else "a port outside 1..65535"
