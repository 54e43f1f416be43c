"""The API key out of any text a server sends back, in every form it can take there.

A server (or a proxy before it) may echo the key as it is, in another case, percent-encoded,
JSON-escaped, base64-encoded (a Basic header, a log line), or only a part of it (cut by its own
truncation, split across a line break). Every such form becomes `***`. Redaction runs on the
whole text before any truncation, so a cut can never leave a piece that no longer matches.
Terminal escape sequences a server sends are removed as a whole (`strip_escapes`) before any
text is printed or stored.
"""

from __future__ import annotations

import base64
import json
import re
from urllib.parse import quote, quote_plus

MASK = "***"
WINDOW = 12  # a run of this many characters of the key (or the whole of a shorter key) is it


# A terminal escape sequence as a whole (CSI `ESC [ ... m`, OSC `ESC ] ... BEL`, two-byte ESC X,
# and their 8-bit C1 forms), so no `[31m` is left behind once the ESC is gone.
_ANSI = re.compile(r"(?:\x1b\[|\x9b)[0-?]*[ -/]*[@-~]|(?:\x1b\]|\x9d)[^\x07\x1b\x9c]*"
                   r"(?:\x07|\x1b\\|\x9c)?|\x1b[ -/]*[0-~]")




def strip_escapes(text: str) -> str:
    """`text` without terminal escape sequences (a server's colours, titles, screen clears)."""
    return _ANSI.sub("", text)


def _encodings(secret: str) -> set[str]:
    raw = secret.encode("utf-8")
    forms = {
        quote(secret, safe=""), quote_plus(secret), json.dumps(secret)[1:-1],
        json.dumps(secret, ensure_ascii=True)[1:-1].replace("/", "\\/"),
        base64.b64encode(raw).decode().rstrip("="),
        base64.urlsafe_b64encode(raw).decode().rstrip("="),
        raw.hex(),
    }
    forms.discard(secret)
    return {f for f in forms if f}


def redact(text: str, secret: str | None) -> str:
    """`text` with every form of `secret` replaced by ***; unchanged when there is no secret."""
    if not secret or not text:
        return text
    for form in sorted(_encodings(secret), key=len, reverse=True):
        text = re.sub(re.escape(form), MASK, text, flags=re.IGNORECASE)
    return _mask_runs(text, secret)


def _mask_runs(text: str, secret: str) -> str:
    """Every character covered by a WINDOW-long piece of the secret (any case) masked, each run
    of masked characters one ***: the whole key, its head, its tail or a part of it."""
    width = min(WINDOW, len(secret))
    low, key = text.lower(), secret.lower()
    covered = bytearray(len(text))
    for start in range(len(key) - width + 1):
        piece = key[start:start + width]
        at = low.find(piece)
        while at >= 0:
            covered[at:at + width] = b"\x01" * width
            at = low.find(piece, at + 1)
    if not any(covered):
        return text
    out, i = [], 0
    while i < len(text):
        if covered[i]:
            while i < len(text) and covered[i]:
                i += 1
            out.append(MASK)
        else:
            out.append(text[i])
            i += 1
    return "".join(out)
