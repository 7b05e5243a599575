"""Reads the parallel lists of constant/demParticles (an OpenFOAM dictionary of
lists: radius, position, fixed, id) into Python lists, for the tests."""
import re

_TOKEN = re.compile(r"[-+0-9.eE]+|[(){};]|[A-Za-z_][A-Za-z0-9_]*")


def _strip(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    # The FoamFile header
    return re.sub(r"FoamFile\s*\{[^}]*\}", " ", text)


def _value(tokens, i):
    """One value at tokens[i]: a number, or a list N(...), N{v}, (...)"""
    t = tokens[i]
    if t == "(":
        items, i = [], i + 1
        while tokens[i] != ")":
            v, i = _value(tokens, i)
            items.append(v)
        return items, i + 1
    if i + 1 < len(tokens) and tokens[i + 1] == "{":
        v, j = _value(tokens, i + 2)
        assert tokens[j] == "}"
        return [v] * int(t), j + 1
    if i + 1 < len(tokens) and tokens[i + 1] == "(":
        items, j = _value(tokens, i + 1)
        assert len(items) == int(t), "list size %s != %d" % (t, len(items))
        return items, j
    return float(t), i + 1


def read(path):
    tokens = _TOKEN.findall(_strip(open(path).read()))
    entries, i = {}, 0
    while i < len(tokens):
        key = tokens[i]
        value, i = _value(tokens, i + 1)
        assert tokens[i] == ";", "expected ; after %s" % key
        entries[key] = value
        i += 1
    return entries
