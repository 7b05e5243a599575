"""The mutations of the fuzzer: JSON scenes, OpenFOAM dictionaries, command lines.

A mutation is a plain dict, the same for the three kinds of input, so that a
regression case (regressions.json) can name one exactly:

    {"op": "set",       "path": "forces.dlvo.range", "value": "1e300"}
    {"op": "delete",    "path": "time.step"}
    {"op": "duplicate", "path": "material.density", "value": "-1"}
    {"op": "add",       "path": "fluid.demSubSteps", "value": "0"}
    {"op": "truncate",  "at": 120}

"value" is the text written in place of the old value (a JSON token, a word of
an OpenFOAM dictionary, a command-line argument). A path is dotted; list
elements and the numbers inside an OpenFOAM value are indexed
("particles.3.radius", "gravity.acceleration.1").
"""
import json
import re

NON_FINITE = ["NaN", "Infinity", "-Infinity", "1e999", "-1e999", "nan", "inf", "-inf"]
EXTREME = ["1e300", "-1e300", "1e-300", "-1e-300", "0", "-0.0", "-1", "1e20", "1e-20",
           "2147483648", "-2147483649", "4294967296", "9223372036854775808",
           "-9223372036854775809", "18446744073709551617",
           "100000000000000000000000000000"]
JSON_WRONG_TYPE = ['"fuzz"', '""', "[]", "{}", "true", "false", "null", "[1, 2]", "[[]]",
                   '{"a": 1}', '"1e-6"', "1.5"]
FOAM_WRONG_TYPE = ["fuzz", '"fuzz"', "(1 2 3)", "()", "{ }", "yes", "1.5", "uniform 1",
                   "((1 2 3))"]
ARG_WRONG_TYPE = ["fuzz", "", "1e-6x", "--log", "0x10", "1,5", "[1]"]

OPS = ["delete", "set_type", "set_nonfinite", "set_extreme", "truncate", "duplicate", "add"]


def describe(m):
    """One line: what the mutation did"""
    if m["op"] == "truncate":
        return "truncate the file after %d characters" % m["at"]
    if m["op"] == "delete":
        return "delete %s" % m["path"]
    return "%s %s = %s" % (m["op"], m["path"], m["value"])


def choose_value(rng, kind, wrong_types):
    if kind == "set_type":
        return rng.choice(wrong_types)
    if kind == "set_nonfinite":
        return rng.choice(NON_FINITE)
    return rng.choice(EXTREME)


def choose_op(rng):
    """The kind of mutation, numbers weighted up: most parameters are numbers"""
    return rng.choices(OPS, weights=[2, 2, 2, 4, 1, 1, 1])[0]


def pick_path(rng, paths):
    """A path, each pattern (list indices as *) as likely as another, so that
    the hundred particles of a bed do not drown the force laws"""
    groups = {}
    for p in paths:
        groups.setdefault(re.sub(r"\.\d+(?=\.|$)", ".*", p), []).append(p)
    pattern = rng.choice(sorted(groups))
    return rng.choice(groups[pattern])


# ---- JSON scenes --------------------------------------------------------------------

class Raw:
    """A token written as it is: a number as it was in the file, NaN, 1e999"""

    def __init__(self, text):
        self.text = text

    def __repr__(self):
        return self.text


class Obj:
    """A JSON object as its (key, value) pairs: keeps the order and allows a key twice"""

    def __init__(self, pairs):
        self.pairs = [list(p) for p in pairs]

    def get(self, key, default=None):
        for k, v in reversed(self.pairs):
            if k == key:
                return v
        return default

    def set(self, key, value):
        for p in self.pairs:
            if p[0] == key:
                p[1] = value
                return
        self.pairs.append([key, value])

    def delete(self, key):
        self.pairs = [p for p in self.pairs if p[0] != key]

    def keys(self):
        return [k for k, _ in self.pairs]


def strip_json_comments(text):
    """The scene format allows // and /* */ comments outside strings"""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        elif text.startswith("//", i):
            while i < n and text[i] != "\n":
                i += 1
        elif text.startswith("/*", i):
            end = text.find("*/", i + 2)
            i = n if end < 0 else end + 2
        else:
            out.append(c)
            i += 1
    return "".join(out)


def parse_json(text):
    return json.loads(strip_json_comments(text), object_pairs_hook=Obj,
                      parse_float=Raw, parse_int=Raw, parse_constant=Raw)


def dump_json(node, indent=0):
    pad = "  " * (indent + 1)
    if isinstance(node, Raw):
        return node.text
    if isinstance(node, Obj):
        if not node.pairs:
            return "{}"
        items = ["%s%s: %s" % (pad, json.dumps(k), dump_json(v, indent + 1))
                 for k, v in node.pairs]
        return "{\n" + ",\n".join(items) + "\n" + "  " * indent + "}"
    if isinstance(node, list):
        return "[" + ", ".join(dump_json(v, indent + 1) for v in node) + "]"
    return json.dumps(node)


def json_paths(node, prefix=""):
    """Every key and list element below node, except the free-text description"""
    paths = []
    if isinstance(node, Obj):
        children = [(k, v) for k, v in node.pairs if k != "description"]
    elif isinstance(node, list):
        children = [(str(i), v) for i, v in enumerate(node)]
    else:
        return paths
    for k, v in children:
        p = prefix + k
        paths.append(p)
        paths.extend(json_paths(v, p + "."))
    return paths


def json_lookup(root, path):
    """(parent, key) of a path; key an int for a list element; None when absent"""
    node = root
    parts = path.split(".")
    for part in parts[:-1]:
        node = json_child(node, part)
        if node is None:
            return None
    if isinstance(node, Obj):
        return node, parts[-1]
    if isinstance(node, list) and parts[-1].isdigit() and int(parts[-1]) < len(node):
        return node, int(parts[-1])
    return None


def json_child(node, part):
    if isinstance(node, Obj):
        return node.get(part)
    if isinstance(node, list) and part.isdigit() and int(part) < len(node):
        return node[int(part)]
    return None


def json_number(root, path):
    """The number at a path, or None when it is absent or not a finite number"""
    found = json_lookup(root, path)
    if found is None:
        return None
    parent, key = found
    value = json_child(parent, str(key))
    if not isinstance(value, Raw):
        return None
    try:
        x = float(value.text)
    except ValueError:
        return None
    return x if x == x and abs(x) != float("inf") else None


# Optional keys of src/dem/sceneFormat.md that a seed may leave out
JSON_OPTIONAL_KEYS = [
    "neighbourSkin", "lockRotation", "restart", "time.step", "time.lambda",
    "time.allowStepAboveBound", "output.interval", "output.progressInterval",
    "output.checkpointInterval", "checks.energy", "checks.energyTolerance",
    "checks.maxOverlapFraction", "material.tangentialStiffness", "material.friction",
    "material.restitution", "forces.dlvo.cutoff", "forces.dlvo.range",
    "forces.dlvo.salinity", "forces.dlvo.valence", "forces.dlvo.wallPotential",
    "forces.dlvo.relativePermittivity", "forces.lubrication.innerCutoff",
    "forces.lubrication.model", "forces.lubrication.normalCutoff",
    "forces.lubrication.tangentialCutoff", "forces.lubrication.pairTangentialCutoff",
    "forces.lubrication.normalGapOffset", "forces.lubrication.pocketDeficit",
    "forces.lubrication.cellSize",
    "forces.damping.translational", "forces.damping.rotational",
    "forces.gravity.fluidDensity", "fluid.demSubSteps", "fluid.maxMach",
    "fluid.vtkInterval", "fluid.pressureGradient", "fluid.solidCollision",
    "fluid.collision", "fluid.magic", "fluid.solidWeighting",
    "fluid.driveOnParticles", "particles.0.velocity", "particles.0.density",
    "particles.0.angularVelocity", "particles.0.fixed",
]


def random_json_mutation(rng, root, text):
    op = choose_op(rng)
    if op == "truncate":
        return {"op": "truncate", "at": rng.randrange(len(text))}
    if op == "add":
        return {"op": "add", "path": rng.choice(JSON_OPTIONAL_KEYS),
                "value": choose_value(rng, rng.choice(["set_type", "set_nonfinite",
                                                       "set_extreme"]), JSON_WRONG_TYPE)}
    path = pick_path(rng, json_paths(root))
    if op == "delete":
        return {"op": "delete", "path": path}
    if op == "duplicate":
        return {"op": "duplicate", "path": path,
                "value": choose_value(rng, rng.choice(["set_type", "set_extreme"]),
                                      JSON_WRONG_TYPE)}
    return {"op": "set", "path": path, "value": choose_value(rng, op, JSON_WRONG_TYPE)}


def apply_json(root, text, m):
    """The mutated scene, as text (root is changed in place). A truncation
    always cuts: at the end of a text shorter than the seed's, its last
    character"""
    if m["op"] == "truncate":
        return text[:min(m["at"], len(text) - 1)]
    value = parse_value(m.get("value"))
    if m["op"] == "add":
        json_add(root, m["path"], value)
        return dump_json(root)
    found = json_lookup(root, m["path"])
    if found is None:
        raise KeyError("the seed has no %s" % m["path"])
    parent, key = found
    if m["op"] == "delete":
        if isinstance(parent, list):
            del parent[key]
        else:
            parent.delete(key)
    elif m["op"] == "set":
        if isinstance(parent, list):
            parent[key] = value
        else:
            parent.set(key, value)
    elif m["op"] == "duplicate":
        if isinstance(parent, list):
            parent.insert(key, value)
        else:
            parent.pairs.append([key, value])
    else:
        raise ValueError("unknown mutation %s" % m["op"])
    return dump_json(root)


def parse_value(text):
    """A value of a mutation as a JSON node; tokens JSON cannot hold stay raw"""
    if text is None:
        return None
    try:
        return parse_json(text)
    except ValueError:
        return Raw(text)


def json_add(root, path, value):
    node = root
    parts = path.split(".")
    for part in parts[:-1]:
        child = json_child(node, part)
        if child is None:
            if not isinstance(node, Obj):
                return
            child = Obj([])
            node.set(part, child)
        node = child
    if isinstance(node, Obj):
        node.set(parts[-1], value)


def set_json_number(root, path, x):
    found = json_lookup(root, path)
    if found is not None:
        parent, key = found
        if isinstance(parent, list):
            parent[key] = Raw(repr(x))
        else:
            parent.set(key, Raw(repr(x)))


# ---- OpenFOAM dictionaries ----------------------------------------------------------

TOKEN = re.compile(r'\s+|//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\])*"|[{}()\[\];]|[^\s{}()\[\];"]+',
                   re.S)


def foam_tokens(text):
    """(text, start, end) of each token, comments and blanks left out"""
    tokens = []
    for m in TOKEN.finditer(text):
        t = m.group(0)
        if t.isspace() or t.startswith("//") or t.startswith("/*"):
            continue
        tokens.append((t, m.start(), m.end()))
    return tokens


def is_number(word):
    try:
        float(word)
        return True
    except ValueError:
        return False


class FoamEntry:
    """One entry of a dictionary: its path and where its parts lie in the text"""

    def __init__(self, path, start, end, value_start, value_end, kind):
        self.path, self.start, self.end = path, start, end
        self.value_start, self.value_end, self.kind = value_start, value_end, kind


def parse_foam(text):
    """The entries of an OpenFOAM dictionary (FoamFile left out), and the
    positions just inside the end of each sub-dictionary (where an entry can be
    added); raises ValueError on text that is not a dictionary"""
    tokens = foam_tokens(text)
    entries, ends = [], {}
    i = parse_foam_body(tokens, 0, "", entries, ends)
    if i != len(tokens):
        raise ValueError("unbalanced braces")
    ends[""] = len(text)
    return [e for e in entries if not e.path.startswith("FoamFile")], ends


def parse_foam_body(tokens, i, prefix, entries, ends):
    while i < len(tokens):
        key, start, _ = tokens[i]
        if key == "}":
            return i
        if key.startswith("#"):
            if i + 1 >= len(tokens):
                raise ValueError("directive without argument")
            entries.append(FoamEntry(prefix + key, start, tokens[i + 1][2],
                                     tokens[i + 1][1], tokens[i + 1][2], "directive"))
            i += 2
            continue
        if i + 1 >= len(tokens):
            raise ValueError("entry without value")
        path = prefix + key.strip('"')
        if tokens[i + 1][0] == "{":
            j = parse_foam_body(tokens, i + 2, path + ".", entries, ends)
            if j >= len(tokens):
                raise ValueError("unclosed dictionary")
            ends[path] = tokens[j][1]
            entries.append(FoamEntry(path, start, tokens[j][2], tokens[i + 1][1],
                                     tokens[j][2], "dict"))
            i = j + 1
            continue
        j, depth = i + 1, 0
        while j < len(tokens) and not (tokens[j][0] == ";" and depth == 0):
            depth += {"(": 1, "{": 1, "[": 1, ")": -1, "}": -1, "]": -1}.get(tokens[j][0], 0)
            if depth < 0:
                raise ValueError("unbalanced value")
            j += 1
        if j >= len(tokens):
            raise ValueError("entry without ';'")
        values = tokens[i + 1:j]
        kind = "scalar" if len(values) == 1 and is_number(values[0][0]) else "value"
        entries.append(FoamEntry(path, start, tokens[j][2], values[0][1] if values else
                                 tokens[j][1], values[-1][2] if values else tokens[j][1],
                                 kind))
        numbers = [t for t in values if is_number(t[0])]
        if len(values) > 1:
            for k, t in enumerate(numbers):
                entries.append(FoamEntry("%s.%d" % (path, k), t[1], t[2], t[1], t[2],
                                         "component"))
        i = j + 1
    return i


def foam_entry(entries, path):
    for e in reversed(entries):
        if e.path == path:
            return e
    return None


def foam_number(text, path):
    """The number of a one-number entry, None when absent, not one or not finite"""
    try:
        entries, _ = parse_foam(text)
    except ValueError:
        return None
    e = foam_entry(entries, path)
    if e is None or e.kind not in ("scalar", "component"):
        return None
    x = float(text[e.value_start:e.value_end])
    return x if x == x and abs(x) != float("inf") else None


def set_foam_value(text, path, value):
    entries, _ = parse_foam(text)
    e = foam_entry(entries, path)
    if e is None:
        return text
    return text[:e.value_start] + value + text[e.value_end:]


def random_foam_mutation(rng, text, optional_keys):
    op = choose_op(rng)
    entries, _ = parse_foam(text)
    if op == "truncate" or not entries:
        return {"op": "truncate", "at": rng.randrange(len(text))}
    if op == "add" and optional_keys:
        return {"op": "add", "path": rng.choice(optional_keys),
                "value": choose_value(rng, rng.choice(["set_type", "set_nonfinite",
                                                       "set_extreme"]), FOAM_WRONG_TYPE)}
    if op == "add":
        op = "set_extreme"
    entry = rng.choice(entries) if op == "delete" else \
        rng.choice([e for e in entries if e.kind != "directive"] or entries)
    if op == "delete":
        return {"op": "delete", "path": entry.path}
    if op == "duplicate":
        return {"op": "duplicate", "path": entry.path,
                "value": choose_value(rng, rng.choice(["set_type", "set_extreme"]),
                                      FOAM_WRONG_TYPE)}
    return {"op": "set", "path": entry.path, "value": choose_value(rng, op, FOAM_WRONG_TYPE)}


def apply_foam(text, m):
    if m["op"] == "truncate":
        return text[:min(m["at"], len(text) - 1)]
    entries, ends = parse_foam(text)
    if m["op"] == "add":
        parent, _, key = m["path"].rpartition(".")
        at = ends.get(parent)
        if at is None:
            # A sub-dictionary the seed leaves out: added with the entry
            return text + "\n%s\n{\n    %s %s;\n}\n" % (parent, key, m["value"])
        return text[:at] + "\n%s %s;\n" % (key, m["value"]) + text[at:]
    e = foam_entry(entries, m["path"])
    if e is None:
        raise KeyError("the dictionary has no %s" % m["path"])
    if m["op"] == "delete":
        return text[:e.start] + text[e.end:]
    if m["op"] == "set":
        value = m["value"] + (";" if e.kind == "dict" else "")
        return text[:e.value_start] + value + text[e.value_end:]
    if m["op"] == "duplicate":
        if e.kind == "component":
            return text[:e.end] + " " + m["value"] + text[e.end:]
        key = m["path"].rpartition(".")[2]
        return text[:e.end] + "\n%s %s;\n" % (key, m["value"]) + text[e.end:]
    raise ValueError("unknown mutation %s" % m["op"])


# ---- command lines ------------------------------------------------------------------

def argv_options(argv):
    """[(index of the option, whether a value follows)]"""
    out = []
    for i, a in enumerate(argv):
        if a.startswith("--"):
            out.append((i, i + 1 < len(argv) and not argv[i + 1].startswith("--")))
    return out


def random_argv_mutation(rng, argv, known_options):
    op = choose_op(rng)
    options = argv_options(argv)
    if op == "truncate":
        return {"op": "truncate", "at": rng.randrange(len(argv))}
    if op == "add" or not options:
        return {"op": "add", "path": rng.choice(known_options),
                "value": choose_value(rng, rng.choice(["set_type", "set_nonfinite",
                                                       "set_extreme"]), ARG_WRONG_TYPE)}
    index, _ = rng.choice(options)
    path = argv[index]
    if op == "delete":
        return {"op": "delete", "path": path}
    if op == "duplicate":
        return {"op": "duplicate", "path": path,
                "value": choose_value(rng, "set_extreme", ARG_WRONG_TYPE)}
    return {"op": "set", "path": path, "value": choose_value(rng, op, ARG_WRONG_TYPE)}


def apply_argv(argv, m):
    argv = list(argv)
    if m["op"] == "truncate":
        return argv[:m["at"]]
    if m["op"] == "add":
        return argv + [m["path"], m["value"]]
    flags = dict(argv_options(argv))
    where = [i for i in flags if argv[i] == m["path"]]
    if not where:
        raise KeyError("the command line has no %s" % m["path"])
    i = where[-1]
    span = 2 if flags[i] else 1
    if m["op"] == "delete":
        return argv[:i] + argv[i + span:]
    if m["op"] == "set":
        return argv[:i + 1] + [m["value"]] + argv[i + span:]
    if m["op"] == "duplicate":
        return argv + [m["path"], m["value"]]
    raise ValueError("unknown mutation %s" % m["op"])
