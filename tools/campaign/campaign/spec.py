"""The campaign file: scenarios x robots x seeds x variants, read from YAML
with every error as FILE:LINE:COLUMN (yaml node marks)."""

import difflib
import hashlib
import json
import os
import re

import yaml

ROOT_KEYS = ("scenarios", "robots", "seeds", "until", "variants")
VARIANT_KEYS = ("name", "preset", "firmware", "sim")
SEED_MAX = 4294967295
ROBOTS_MAX = 4096
NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.+-]*$")


class CampaignError(Exception):
    """A bad campaign file: str() is "FILE:LINE:COLUMN: message"."""

    def __init__(self, path, mark, message):
        self.path = path
        self.line = mark.line + 1 if mark is not None else 0
        self.column = mark.column + 1 if mark is not None else 0
        self.message = message
        super().__init__(str(self))

    def __str__(self):
        if self.line:
            return "%s:%d:%d: %s" % (self.path, self.line, self.column,
                                     self.message)
        return "%s: %s" % (self.path, self.message)


class Variant:
    """A name, an optional preset and firmware overrides. sets holds
    (name, VALUE text as sil_run --set reads it, yaml key node)."""

    def __init__(self, name, preset=None, sets=(), preset_node=None,
                 node=None, physics_step=None):
        self.name = name
        self.preset = preset
        self.sets = list(sets)
        self.preset_node = preset_node
        self.node = node
        self.physics_step = physics_step  # sim.physics_step_s, or None

    def sil_run_args(self):
        args = []
        if self.preset is not None:
            args += ["--preset", self.preset]
        for name, text, _ in self.sets:
            args += ["--set", "%s=%s" % (name, text)]
        if self.physics_step is not None:
            args += ["--physics-step", repr(self.physics_step)]
        return args

    def describe(self):
        out = {"name": self.name, "preset": self.preset,
               "firmware": {n: t for n, t, _ in self.sets}}
        if self.physics_step is not None:
            out["sim"] = {"physics_step_s": self.physics_step}
        return out


class Campaign:
    """A campaign file read and checked (paths made absolute)."""

    def __init__(self, path, scenarios, robots, seeds, until, variants,
                 scenario_nodes):
        self.path = path
        self.scenarios = scenarios          # absolute paths
        self.robots = robots                # list of int, or [None]
        self.seeds = seeds                  # list of int
        self.until = until                  # float or None
        self.variants = variants            # list of Variant
        self.scenario_nodes = scenario_nodes

    def identity(self):
        """What makes two campaign folders the same campaign."""
        doc = {"scenarios": self.scenarios, "robots": self.robots,
               "seeds": self.seeds, "until": self.until,
               "variants": [v.describe() for v in self.variants]}
        text = json.dumps(doc, sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()


def _mark(node):
    return node.start_mark if node is not None else None


def _type_name(node):
    if isinstance(node, yaml.SequenceNode):
        return "a list"
    if isinstance(node, yaml.MappingNode):
        return "a mapping"
    if node.value in ("", "~", "null", "Null", "NULL") and not node.style:
        return "nothing"
    return "%s'%s'" % ("the quoted text " if node.style else "the text ",
                       node.value)


class _Reader:
    def __init__(self, path):
        self.path = path

    def fail(self, node, message):
        raise CampaignError(self.path, _mark(node), message)

    def mapping(self, node, what, keys):
        """{key: (key node, value node)}, unknown and duplicate keys
        refused."""
        if not isinstance(node, yaml.MappingNode):
            self.fail(node, "%s: expected a mapping of keys, found %s"
                      % (what, _type_name(node)))
        out = {}
        for k, v in node.value:
            if not isinstance(k, yaml.ScalarNode):
                self.fail(k, "keys in %s must be words" % what)
            if k.value not in keys:
                near = difflib.get_close_matches(k.value, keys, 1)
                hint = " (did you mean '%s'?)" % near[0] if near else ""
                self.fail(k, "unknown key '%s' in %s%s; valid keys: %s"
                          % (k.value, what, hint, ", ".join(keys)))
            if k.value in out:
                self.fail(k, "duplicate key '%s' in %s (first given at "
                          "line %d)" % (k.value, what,
                                        out[k.value][0].start_mark.line + 1))
            out[k.value] = (k, v)
        return out

    def scalar(self, node, what):
        if not isinstance(node, yaml.ScalarNode) or _type_name(node) == \
                "nothing":
            self.fail(node, "%s: expected a value, found %s"
                      % (what, _type_name(node)))
        return node.value

    def integer(self, node, what, lo, hi):
        text = self.scalar(node, what)
        if node.style or not re.match(r"^[+-]?[0-9]+$", text):
            self.fail(node, "%s: expected a whole number, found %s"
                      % (what, _type_name(node)))
        v = int(text)
        if not lo <= v <= hi:
            self.fail(node, "%s must be >= %d and <= %d, not %d"
                      % (what, lo, hi, v))
        return v

    def number(self, node, what):
        text = self.scalar(node, what)
        try:
            if node.style:
                raise ValueError
            v = float(text)
        except ValueError:
            self.fail(node, "%s: expected a number, found %s"
                      % (what, _type_name(node)))
        if not v > 0 or v == float("inf"):
            self.fail(node, "%s must be a positive number of seconds, "
                      "not %s" % (what, text))
        return v

    def text(self, node, what):
        return self.scalar(node, what)

    def list_of(self, node, what):
        """A list's items; a single value counts as a list of one."""
        if isinstance(node, yaml.SequenceNode):
            if not node.value:
                self.fail(node, "%s: the list is empty" % what)
            return node.value
        if isinstance(node, yaml.MappingNode):
            self.fail(node, "%s: expected a list, found a mapping" % what)
        return [node]


def _seeds(r, node):
    out, seen = [], {}
    for item in r.list_of(node, "seeds"):
        text = r.scalar(item, "seeds")
        m = re.match(r"^\s*([0-9]+)\s*-\s*([0-9]+)\s*$", text)
        if m and not item.style:
            lo, hi = int(m.group(1)), int(m.group(2))
            if lo > hi:
                r.fail(item, "seeds: the range %s runs backwards" % text)
            if hi > SEED_MAX:
                r.fail(item, "seeds: %d is above %d" % (hi, SEED_MAX))
            if hi - lo >= 1000000:
                r.fail(item, "seeds: the range %s holds more than a "
                       "million seeds" % text)
            values = range(lo, hi + 1)
        else:
            if item.style or not re.match(r"^[0-9]+$", text):
                r.fail(item, "seeds: expected a seed (a whole number) or a "
                       "range like 1-50, found %s" % _type_name(item))
            values = [r.integer(item, "seeds", 0, SEED_MAX)]
        for s in values:
            if s in seen:
                r.fail(item, "seeds: seed %d is given twice (first at line "
                       "%d)" % (s, seen[s] + 1))
            seen[s] = item.start_mark.line
            out.append(s)
    return out


def _flow_text(r, node, what):
    """The YAML text sil_run --set reads for node: scalars as written
    (quoted ones stay quoted, so sil_run refuses them as it would in a
    scenario), lists as flow lists."""
    if isinstance(node, yaml.SequenceNode):
        return "[" + ", ".join(_flow_text(r, n, what)
                               for n in node.value) + "]"
    if isinstance(node, yaml.MappingNode):
        r.fail(node, "%s: expected a number or a list of rows, found a "
               "mapping" % what)
    if node.style:
        return json.dumps(node.value)
    if any(c in node.value for c in ",[]{}#\n"):
        r.fail(node, "%s: expected a number, found %s"
               % (what, _type_name(node)))
    return node.value


def _variant(r, node, index, names):
    what = "variants[%d]" % index
    keys = r.mapping(node, what, VARIANT_KEYS)
    if "name" not in keys:
        r.fail(node, "%s: missing required key 'name'" % what)
    name_node = keys["name"][1]
    name = r.text(name_node, what + ".name")
    if not NAME_RE.match(name) or len(name) > 64:
        r.fail(name_node, "%s.name: '%s' must be letters, digits and _ . "
               "+ - (it names folders), at most 64" % (what, name))
    if name in names:
        r.fail(name_node, "%s.name: variant '%s' is given twice (first at "
               "line %d)" % (what, name, names[name] + 1))
    names[name] = name_node.start_mark.line
    preset, preset_node = None, None
    if "preset" in keys:
        preset_node = keys["preset"][1]
        preset = r.text(preset_node, what + ".preset")
    sets = []
    if "firmware" in keys:
        fw = keys["firmware"][1]
        if not isinstance(fw, yaml.MappingNode):
            r.fail(fw, "%s.firmware: expected a mapping of parameter names "
                   "to values, found %s" % (what, _type_name(fw)))
        seen = set()
        for k, v in fw.value:
            if not isinstance(k, yaml.ScalarNode) or \
                    not re.match(r"^[a-z_0-9]+$", k.value):
                r.fail(k, "%s.firmware: '%s' is not a parameter name"
                       % (what, getattr(k, "value", "?")))
            if k.value in seen:
                r.fail(k, "%s.firmware: duplicate key '%s'"
                       % (what, k.value))
            seen.add(k.value)
            sets.append((k.value, _flow_text(r, v, "%s.firmware.%s"
                                             % (what, k.value)), k))
    step = None
    if "sim" in keys:
        sim = r.mapping(keys["sim"][1], what + ".sim", ("physics_step_s",))
        if "physics_step_s" not in sim:
            r.fail(keys["sim"][1], "%s.sim: the only key is "
                   "'physics_step_s'" % what)
        step = r.number(sim["physics_step_s"][1],
                        what + ".sim.physics_step_s")
    return Variant(name, preset, sets, preset_node, node, step)


def load(path):
    """Read and check the campaign file at path. Raises CampaignError."""
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise CampaignError(path, None, "cannot read it: %s" % e.strerror)
    except UnicodeDecodeError:
        raise CampaignError(path, None, "not UTF-8 text")
    try:
        docs = list(yaml.compose_all(text))
    except yaml.MarkedYAMLError as e:
        raise CampaignError(path, e.problem_mark,
                            "YAML syntax error: %s" % e.problem)
    if not docs or docs[0] is None:
        raise CampaignError(path, None, "the file holds no campaign: it is "
                            "empty or only comments")
    if len(docs) > 1:
        raise CampaignError(path, docs[1].start_mark, "a second YAML "
                            "document: a campaign file holds exactly one")
    r = _Reader(path)
    root = docs[0]
    keys = r.mapping(root, "the campaign", ROOT_KEYS)
    for required in ("scenarios", "seeds"):
        if required not in keys:
            r.fail(root, "the campaign: missing required key '%s'"
                   % required)
    base = os.path.dirname(os.path.abspath(path))
    scenarios, nodes = [], []
    for item in r.list_of(keys["scenarios"][1], "scenarios"):
        p = r.text(item, "scenarios")
        full = os.path.normpath(os.path.join(base, p))
        if not os.path.isfile(full):
            r.fail(item, "scenarios: no such file '%s' (paths are relative "
                   "to the campaign file's folder)" % p)
        if full in scenarios:
            r.fail(item, "scenarios: '%s' is given twice" % p)
        scenarios.append(full)
        nodes.append(item)
    robots = [None]
    if "robots" in keys:
        robots = []
        for item in r.list_of(keys["robots"][1], "robots"):
            n = r.integer(item, "robots", 1, ROBOTS_MAX)
            if n in robots:
                r.fail(item, "robots: %d is given twice" % n)
            robots.append(n)
    seeds = _seeds(r, keys["seeds"][1])
    until = None
    if "until" in keys:
        until = r.number(keys["until"][1], "until")
    variants = []
    if "variants" in keys:
        names = {}
        vnode = keys["variants"][1]
        if not isinstance(vnode, yaml.SequenceNode) or not vnode.value:
            r.fail(vnode, "variants: expected a list of {name, preset, sim, "
                   "firmware}, found %s" % ("an empty list" if isinstance(
                       vnode, yaml.SequenceNode) else _type_name(vnode)))
        for i, item in enumerate(vnode.value):
            variants.append(_variant(r, item, i, names))
    else:
        variants.append(Variant("default"))
    return Campaign(os.path.abspath(path), scenarios, robots, seeds, until,
                    variants, nodes)


def scenario_label(path, all_paths):
    """exp1 for .../exp1.yaml; with the parent folder when two scenarios
    share a file name."""
    stem = os.path.splitext(os.path.basename(path))[0]
    same = [p for p in all_paths
            if os.path.splitext(os.path.basename(p))[0] == stem]
    if len(same) > 1:
        stem = os.path.basename(os.path.dirname(path)) + "_" + stem
    return stem
