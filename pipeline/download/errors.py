"""What a download fails with (one line naming the file and what went wrong), its report, and
credentials masked in messages."""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

from pipeline.llm.redact import strip_escapes

# Credentials a user may type into a source URL: user info, an OpenAI-style key or a parameter
# named like a key. The server may need them, so they are used as typed, but masked in messages.
_URL_USERINFO = re.compile(r"(?<=://)[^/\s@]+@")


_URL_KEY_PARAM = re.compile(
    r"((?:api[_-]?key|apikey|key|token|access[_-]?token|auth|authorization|secret|password"
    r"|passwd|pwd|sig|signature|bearer)=)[^&#;/\s]+", re.IGNORECASE)


_OPENAI_KEY = re.compile(r"sk-[A-Za-z0-9_\-]{8,}")


def mask_url_credentials(text: str) -> str:
    """`text` with what looks like credentials inside a URL replaced by ***: `user:key@`, a
    key-named parameter's value and an OpenAI-style key."""
    text = _URL_USERINFO.sub("***@", text)
    text = _URL_KEY_PARAM.sub(lambda m: m.group(1) + "***", text)
    return _OPENAI_KEY.sub("***", text)


class DownloadError(RuntimeError):
    """The download cannot complete; the message names the file and what went wrong."""


class NotTheFile(DownloadError):
    """The source sent something that is plainly not the file (an HTML page)."""


class TransferFailed(Exception):
    """A transfer broke off (connection dropped, short body); worth resuming."""


class Stopped(Exception):
    """The run was interrupted: the transfer stops at the chunk it is on, its partial kept."""


class DownloadInterrupted(DownloadError):
    """Ctrl-C: the transfers stopped, the partial files stay for the next run to resume."""


@dataclass
class DownloadReport:
    files: int  # files the selection holds
    fetched: int  # files transferred this time
    skipped: int  # files already in DEST and verified
    bytes: int  # bytes transferred this time


def printable(text: str) -> str:
    """One line without control characters (a server's terminal escapes are not printed)."""
    text = strip_escapes(text)
    return " ".join("".join(c for c in text if unicodedata.category(c) != "Cc").split())
