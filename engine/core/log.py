"""The ``mimika`` logger: messages go to stderr as ``mimika: …`` unless the host configures logging itself."""

from __future__ import annotations

import logging

log = logging.getLogger("mimika")
if not log.handlers:
    _handler = logging.StreamHandler()
    _handler.setFormatter(logging.Formatter("mimika: %(message)s"))
    log.addHandler(_handler)
    log.propagate = False
