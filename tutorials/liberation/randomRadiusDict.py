#!/usr/bin/env python3
"""The placeParticlesDict of the random-radius bed (paper 4.3, Fig 22): the
fixed bottom layer of the uniform bed as it is, and its free particles
(intermediate and sparse top layer) at the same centres as an `explicit`
layer with radii drawn uniformly in 1 +- 0.5 um (placeParticles' seeded
generator). "A face-centred cubic array is still used but free particles are
randomly sized."

Usage: randomRadiusDict.py UNIFORM_CASE OUTPUT_DICT
  UNIFORM_CASE: a case where placeParticles has written constant/demParticles
  for the uniform bed and whose system/placeParticlesDict made it.
"""
import re
import sys


def foam_list(text, key):
    """The entries of `key N ( ... );` or `key N{value};` in an OpenFOAM file."""
    m = re.search(r"^%s\s+(\d+)\s*\{([^}]*)\}\s*;" % key, text, re.M)
    if m:
        return [m.group(2).strip()] * int(m.group(1))
    m = re.search(r"^%s\s+(\d+)\s*\((.*?)\)\s*;" % key, text, re.M | re.S)
    if not m:
        sys.exit("randomRadiusDict: no list '%s' in demParticles" % key)
    body = m.group(2)
    items = re.findall(r"\([^()]*\)", body) if "(" in body else body.split()
    if len(items) != int(m.group(1)):
        sys.exit("randomRadiusDict: list '%s' has %d entries, expected %s"
                 % (key, len(items), m.group(1)))
    return items


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    case, output = sys.argv[1:]
    text = open(case + "/constant/demParticles").read()
    positions = foam_list(text, "position")
    fixed = foam_list(text, "fixed")
    free = [p for p, f in zip(positions, fixed) if f.strip() in ("0", "false", "no")]
    uniform = open(case + "/system/placeParticlesDict").read()
    # Keep the header and the bottom layer; replace the free layers
    start = uniform.index("    intermediate\n")
    end = uniform.rindex("}", 0, uniform.rindex("// ****"))
    explicit = """    free
    {
        type        explicit;
        radius      uniform (0.5e-6 1.5e-6);    // 1 +- 0.5 um
        seed        22;
        fixed       no;
        positions
        (
%s
        );
    }
""" % "\n".join("            " + p for p in free)
    with open(output, "w") as f:
        f.write(uniform[:start] + explicit + uniform[end:])


if __name__ == "__main__":
    main()
