"""Who may send runs to a Dask scheduler: its address checked, and Dask's TLS credentials.

Anyone who can reach a Dask scheduler can run code as the user on every worker. A plain `tcp://`
(or `ws://`, `ucx://`) scheduler is accepted on the loopback only, unless the user says the network
is private (`--insecure`); `tls://` and `wss://` take the credentials of `--tls-ca-file`,
`--tls-cert` and `--tls-key`, or, without them, those of Dask's own configuration
(`distributed.comm.tls.*`).
"""

from __future__ import annotations

import ipaddress
import re
from pathlib import Path
from typing import Any

from tampbench.errors import ConfigError

SCHEDULER_ADDRESS = re.compile(r"(tcp|tls|ws|wss|ucx)://(\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9_.-]+):(\d{1,5})")
ENCRYPTED = ("tls", "wss")


def is_loopback(host: str) -> bool:
    """`localhost`, 127.0.0.0/8 or ::1."""
    if host.lower() == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def check_scheduler_address(address: str, *, insecure: bool = False, credentials: bool = False) -> str:
    """`address` if it names a Dask scheduler as PROTOCOL://HOST:PORT that may be used, else a
    ConfigError that says what is expected (checked before any run starts)."""
    match = SCHEDULER_ADDRESS.fullmatch(address.strip())
    if match is None or not 0 < int(match.group(3)) < 65536:
        raise ConfigError(
            f"--scheduler: expected a Dask scheduler address like tls://HOST:8786 (protocol tcp, tls, ws, "
            f"wss or ucx, a host and a port), got {address[:100]!r}"
        )
    protocol, host = match.group(1), match.group(2)
    if protocol not in ENCRYPTED:
        if credentials:
            raise ConfigError(
                f"--scheduler: {address.strip()} is not encrypted: the --tls-* options need a tls:// address"
            )
        if not is_loopback(host) and not insecure:
            raise ConfigError(
                f"--scheduler: refusing plain {protocol}:// to {host}: anyone who can reach that scheduler "
                "can run code on its workers; use tls:// with --tls-ca-file/--tls-cert/--tls-key (or Dask's "
                "distributed.comm.tls configuration), or --insecure on a network only you can reach"
            )
    return address.strip()


def dask_security(ca_file: Path | None, cert: Path | None, key: Path | None) -> Any:
    """Dask's `Security` for a client holding these credentials, or None (Dask's own configuration
    then applies) when none is given; all three go together."""
    given = {"--tls-ca-file": ca_file, "--tls-cert": cert, "--tls-key": key}
    if not any(given.values()):
        return None
    absent = [name for name, path in given.items() if path is None]
    if absent:
        raise ConfigError(
            f"{', '.join(absent)}: needed with {', '.join(n for n in given if n not in absent)}"
        )
    for name, path in given.items():
        if not Path(str(path)).is_file():
            raise ConfigError(f"{name}: {path} is not a file")
    try:
        from distributed.security import Security
    except ImportError:
        raise ConfigError(
            "the --tls-* options need the `distributed` extra: pip install 'tampbench[distributed]'"
        ) from None
    return Security(
        require_encryption=True, tls_ca_file=str(ca_file), tls_client_cert=str(cert), tls_client_key=str(key)
    )
