"""JSON as BT.CPP's publisher reads it (nlohmann::json 3.11), down to its error messages.

Groot2 shows the publisher's error replies; BT.CPP sends nlohmann's exception texts, e.g.
``[json.exception.parse_error.101] parse error at line 1, column 3: syntax error while
parsing object key - invalid literal; last read: '{no'; expected string literal``.
`parse` follows nlohmann's lexer and parser (which characters a token has consumed, where
it stops, the line/column count), `at` and the `get_*` helpers its accessors.
"""

from __future__ import annotations

import math
from typing import Any

from ..errors import ClothbtError

MAX_DEPTH = 256  # nlohmann has no limit; Python's stack does


class JsonError(ClothbtError):
    """`str(exc)` is the message nlohmann would give."""


_EOF = -1
_WHITESPACE = frozenset(b" \t\n\r")
_CONTROL_NAMES = (
    "NUL", "SOH", "STX", "ETX", "EOT", "ENQ", "ACK", "BEL", "BS", "HT", "LF", "VT", "FF", "CR",
    "SO", "SI", "DLE", "DC1", "DC2", "DC3", "DC4", "NAK", "SYN", "ETB", "CAN", "EM", "SUB", "ESC",
    "FS", "GS", "RS", "US",
)  # fmt: skip
_SHORT_ESCAPES = {0x08: "b", 0x09: "t", 0x0A: "n", 0x0C: "f", 0x0D: "r"}
_ESCAPES = {ord('"'): '"', ord("\\"): "\\", ord("/"): "/", ord("b"): "\b", ord("f"): "\f",
            ord("n"): "\n", ord("r"): "\r", ord("t"): "\t"}  # fmt: skip

# token kinds, named as nlohmann's token_type_name() says them
T_TRUE, T_FALSE, T_NULL = "true literal", "false literal", "null literal"
T_STRING, T_NUMBER = "string literal", "number literal"
T_BEGIN_ARRAY, T_BEGIN_OBJECT, T_END_ARRAY, T_END_OBJECT = "'['", "'{'", "']'", "'}'"
T_NAME_SEPARATOR, T_VALUE_SEPARATOR = "':'", "','"
T_ERROR, T_END, T_LITERAL_OR_VALUE = "<parse error>", "end of input", "'[', '{', or a literal"
_STRUCTURAL = {ord("["): T_BEGIN_ARRAY, ord("]"): T_END_ARRAY, ord("{"): T_BEGIN_OBJECT,
               ord("}"): T_END_OBJECT, ord(":"): T_NAME_SEPARATOR,
               ord(","): T_VALUE_SEPARATOR}  # fmt: skip
_LITERALS = {ord("t"): (b"true", T_TRUE, True), ord("f"): (b"false", T_FALSE, False),
             ord("n"): (b"null", T_NULL, None)}  # fmt: skip


class _Lexer:
    def __init__(self, data: bytes):
        self.data = data
        self.at = 0
        self.current = _EOF
        self.next_unget = False
        self.chars_total = 0
        self.chars_line = 0
        self.lines = 0
        self.token = bytearray()  # what nlohmann's get_token_string() reports
        self.error = ""
        self.value: Any = None

    # -- characters ----------------------------------------------------------------------
    def get(self) -> int:
        self.chars_total += 1
        self.chars_line += 1
        if self.next_unget:
            self.next_unget = False
        elif self.at < len(self.data):
            self.current = self.data[self.at]
            self.at += 1
        else:
            self.current = _EOF
        if self.current != _EOF:
            self.token.append(self.current)
            if self.current == 0x0A:
                self.lines += 1
                self.chars_line = 0
        return self.current

    def unget(self) -> None:
        self.next_unget = True
        self.chars_total -= 1
        if self.chars_line == 0:
            if self.lines > 0:
                self.lines -= 1
        else:
            self.chars_line -= 1
        if self.current != _EOF:
            self.token.pop()

    def reset(self) -> None:
        self.token = bytearray()
        if self.current != _EOF:
            self.token.append(self.current)

    def token_string(self) -> str:
        out = []
        for byte in self.token:
            out.append(f"<U+{byte:04X}>" if byte <= 0x1F else chr(byte))
        return "".join(out).encode("latin-1").decode("utf-8", errors="replace")

    def position(self) -> str:
        return f"line {self.lines + 1}, column {self.chars_line}"

    # -- tokens --------------------------------------------------------------------------
    def scan(self) -> str:
        if self.chars_total == 0 and not self._skip_bom():
            self.error = "invalid BOM; must be 0xEF 0xBB 0xBF if given"
            return T_ERROR
        while self.get() in _WHITESPACE:
            pass
        c = self.current
        if c in _STRUCTURAL:
            return _STRUCTURAL[c]
        if c in _LITERALS:
            text, kind, value = _LITERALS[c]
            for expected in text[1:]:
                if self.get() != expected:
                    self.error = "invalid literal"
                    return T_ERROR
            self.value = value
            return kind
        if c == ord('"'):
            return self._string()
        if c == ord("-") or ord("0") <= c <= ord("9"):
            return self._number()
        if c in (0, _EOF):
            return T_END
        self.error = "invalid literal"
        return T_ERROR

    def _skip_bom(self) -> bool:
        if self.get() == 0xEF:
            return self.get() == 0xBB and self.get() == 0xBF
        self.unget()
        return True

    def _string(self) -> str:
        self.reset()
        chars: list[str] = []
        raw = bytearray()  # UTF-8 bytes not yet decoded

        def flush() -> None:
            if raw:
                chars.append(raw.decode("utf-8"))
                raw.clear()

        while True:
            c = self.get()
            if c == _EOF:
                self.error = "invalid string: missing closing quote"
                return T_ERROR
            if c == ord('"'):
                flush()
                self.value = "".join(chars)
                return T_STRING
            if c == ord("\\"):
                flush()
                e = self.get()
                if e in _ESCAPES:
                    chars.append(_ESCAPES[e])
                    continue
                if e != ord("u"):
                    self.error = "invalid string: forbidden character after backslash"
                    return T_ERROR
                code = self._codepoint()
                if code < 0:
                    self.error = "invalid string: '\\u' must be followed by 4 hex digits"
                    return T_ERROR
                if 0xD800 <= code <= 0xDBFF:
                    if self.get() != ord("\\") or self.get() != ord("u"):
                        self.error = ("invalid string: surrogate U+D800..U+DBFF must be "
                                      "followed by U+DC00..U+DFFF")  # fmt: skip
                        return T_ERROR
                    low = self._codepoint()
                    if low < 0:
                        self.error = "invalid string: '\\u' must be followed by 4 hex digits"
                        return T_ERROR
                    if not 0xDC00 <= low <= 0xDFFF:
                        self.error = ("invalid string: surrogate U+D800..U+DBFF must be "
                                      "followed by U+DC00..U+DFFF")  # fmt: skip
                        return T_ERROR
                    code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00)
                elif 0xDC00 <= code <= 0xDFFF:
                    self.error = ("invalid string: surrogate U+DC00..U+DFFF must follow "
                                  "U+D800..U+DBFF")  # fmt: skip
                    return T_ERROR
                chars.append(chr(code))
                continue
            if c <= 0x1F:
                short = _SHORT_ESCAPES.get(c)
                escapes = f"\\u{c:04X}" + (f" or \\{short}" if short else "")
                self.error = (f"invalid string: control character U+{c:04X} "
                              f"({_CONTROL_NAMES[c]}) must be escaped to {escapes}")  # fmt: skip
                return T_ERROR
            if c < 0x80:
                raw.append(c)
                continue
            if not self._utf8_tail(c, raw):
                self.error = "invalid string: ill-formed UTF-8 byte"
                return T_ERROR

    def _utf8_tail(self, lead: int, raw: bytearray) -> bool:
        """Well-formed UTF-8 (RFC 3629 ranges), as nlohmann checks it."""
        if 0xC2 <= lead <= 0xDF:
            ranges = [(0x80, 0xBF)]
        elif lead == 0xE0:
            ranges = [(0xA0, 0xBF), (0x80, 0xBF)]
        elif 0xE1 <= lead <= 0xEC or 0xEE <= lead <= 0xEF:
            ranges = [(0x80, 0xBF)] * 2
        elif lead == 0xED:
            ranges = [(0x80, 0x9F), (0x80, 0xBF)]
        elif lead == 0xF0:
            ranges = [(0x90, 0xBF), (0x80, 0xBF), (0x80, 0xBF)]
        elif 0xF1 <= lead <= 0xF3:
            ranges = [(0x80, 0xBF)] * 3
        elif lead == 0xF4:
            ranges = [(0x80, 0x8F), (0x80, 0xBF), (0x80, 0xBF)]
        else:
            return False
        raw.append(lead)
        for low, high in ranges:
            c = self.get()
            if not low <= c <= high:
                return False
            raw.append(c)
        return True

    def _codepoint(self) -> int:
        code = 0
        for _ in range(4):
            c = self.get()
            digit = bytes([c]).decode("latin-1") if c != _EOF else ""
            if digit not in "0123456789abcdefABCDEF" or not digit:
                return -1
            code = code * 16 + int(digit, 16)
        return code

    def _number(self) -> str:
        self.reset()
        is_float = False
        c = self.current
        if c == ord("-"):
            c = self.get()
            if not ord("0") <= c <= ord("9"):
                self.error = "invalid number; expected digit after '-'"
                return T_ERROR
        if c != ord("0"):
            while ord("0") <= self.get() <= ord("9"):
                pass
        else:
            self.get()
        c = self.current
        if c == ord("."):
            is_float = True
            if not ord("0") <= self.get() <= ord("9"):
                self.error = "invalid number; expected digit after '.'"
                return T_ERROR
            while ord("0") <= self.get() <= ord("9"):
                pass
            c = self.current
        if c in (ord("e"), ord("E")):
            is_float = True
            c = self.get()
            if c in (ord("+"), ord("-")):
                if not ord("0") <= self.get() <= ord("9"):
                    self.error = "invalid number; expected digit after exponent sign"
                    return T_ERROR
            elif not ord("0") <= c <= ord("9"):
                self.error = "invalid number; expected '+', '-', or digit after exponent"
                return T_ERROR
            while ord("0") <= self.get() <= ord("9"):
                pass
        self.unget()
        text = bytes(self.token).decode("ascii")
        if not is_float:
            value = int(text)
            if -(2**63) <= value < 2**64:
                self.value = value
                return T_NUMBER
        self.value = float(text)
        return T_NUMBER


class _Parser:
    def __init__(self, data: bytes):
        self.lexer = _Lexer(data)
        self.last = ""

    def next_token(self) -> str:
        self.last = self.lexer.scan()
        return self.last

    def fail(self, expected: str | None, context: str) -> JsonError:
        lexer = self.lexer
        message = f"syntax error while parsing {context} - "
        if self.last == T_ERROR:
            message += f"{lexer.error}; last read: '{lexer.token_string()}'"
        else:
            message += f"unexpected {self.last}"
        if expected is not None:
            message += f"; expected {expected}"
        return JsonError(f"[json.exception.parse_error.101] parse error at "
                         f"{lexer.position()}: {message}")  # fmt: skip

    def value(self, depth: int) -> Any:
        if depth > MAX_DEPTH:
            raise JsonError(f"JSON nested deeper than {MAX_DEPTH} levels")
        token = self.last
        if token == T_BEGIN_OBJECT:
            return self._object(depth)
        if token == T_BEGIN_ARRAY:
            return self._array(depth)
        if token in (T_TRUE, T_FALSE, T_NULL, T_STRING):
            return self.lexer.value
        if token == T_NUMBER:
            number = self.lexer.value
            if isinstance(number, float) and not math.isfinite(number):
                raise JsonError(f"[json.exception.out_of_range.406] number overflow parsing "
                                f"'{self.lexer.token_string()}'")  # fmt: skip
            return number
        if token == T_ERROR:
            raise self.fail(None, "value")
        if token == T_END and self.lexer.chars_total == 1:
            raise JsonError(
                f"[json.exception.parse_error.101] parse error at {self.lexer.position()}: "
                "attempting to parse an empty input; check that your input string or stream "
                "contains the expected JSON"
            )
        raise self.fail(T_LITERAL_OR_VALUE, "value")

    def _object(self, depth: int) -> dict[str, Any]:
        result: dict[str, Any] = {}
        if self.next_token() == T_END_OBJECT:
            return result
        while True:
            if self.last != T_STRING:
                raise self.fail(T_STRING, "object key")
            key = self.lexer.value
            if self.next_token() != T_NAME_SEPARATOR:
                raise self.fail(T_NAME_SEPARATOR, "object separator")
            self.next_token()
            result[key] = self.value(depth + 1)
            token = self.next_token()
            if token == T_VALUE_SEPARATOR:
                self.next_token()
                continue
            if token == T_END_OBJECT:
                return result
            raise self.fail(T_END_OBJECT, "object")

    def _array(self, depth: int) -> list[Any]:
        result: list[Any] = []
        if self.next_token() == T_END_ARRAY:
            return result
        while True:
            result.append(self.value(depth + 1))
            token = self.next_token()
            if token == T_VALUE_SEPARATOR:
                self.next_token()
                continue
            if token == T_END_ARRAY:
                return result
            raise self.fail(T_END_ARRAY, "array")


def parse(data: bytes) -> Any:
    """nlohmann::json::parse(data): the value, or JsonError with nlohmann's message."""
    parser = _Parser(data)
    parser.next_token()
    value = parser.value(0)
    if parser.next_token() != T_END:
        raise parser.fail(T_END, "value")
    return value


# -- accessors ---------------------------------------------------------------------------
def type_name(value: Any) -> str:
    """nlohmann's type_name()."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "boolean"
    if isinstance(value, (int, float)):
        return "number"
    if isinstance(value, str):
        return "string"
    if isinstance(value, list):
        return "array"
    return "object"


def at(value: Any, key: str) -> Any:
    """json.at(key)."""
    if not isinstance(value, dict):
        raise JsonError(f"[json.exception.type_error.304] cannot use at() with {type_name(value)}")
    if key not in value:
        raise JsonError(f"[json.exception.out_of_range.403] key '{key}' not found")
    return value[key]


def get_int(value: Any, bits: int, signed: bool) -> int:
    """json.get<intN_t / uintN_t>(): numbers and booleans convert, wrapping as C++ casts do."""
    if isinstance(value, bool):
        number = int(value)
    elif isinstance(value, int):
        number = value
    elif isinstance(value, float) and math.isfinite(value):
        number = int(value)
    elif isinstance(value, float):
        number = 0
    else:
        raise JsonError(
            f"[json.exception.type_error.302] type must be number, but is {type_name(value)}"
        )
    number &= (1 << bits) - 1
    if signed and number >= 1 << (bits - 1):
        number -= 1 << bits
    return number


def get_bool(value: Any) -> bool:
    if not isinstance(value, bool):
        raise JsonError(
            f"[json.exception.type_error.302] type must be boolean, but is {type_name(value)}"
        )
    return value


def get_str(value: Any) -> str:
    if not isinstance(value, str):
        raise JsonError(
            f"[json.exception.type_error.302] type must be string, but is {type_name(value)}"
        )
    return value
