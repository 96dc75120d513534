#!/usr/bin/env python3
"""Writes the two large spec files of the README's `lie check` timings into a directory:

- e8.lie: E8 in its Chevalley basis, declared bracket by bracket (as `lie extend` prints
  `algebra E8 = e(8);`), with a `system` item;
- gl32.lie: gl(32) in its matrix units E_ij, [E_ij, E_kl] = δ_jk E_il − δ_li E_kj, every non-zero
  bracket declared, with a `system` item.

Run from the repository root after `cargo build --release`:
    python3 benches/large_specs.py DIR
    perf stat -r 30 target/release/lie check DIR/e8.lie
"""
import os
import subprocess
import sys


def gl(n):
    names = [f"E{i}_{j}" for i in range(1, n + 1) for j in range(1, n + 1)]
    index = {(i, j): (i - 1) * n + (j - 1) for i in range(1, n + 1) for j in range(1, n + 1)}
    out = ["algebra G {", "    basis " + ", ".join(names) + ";"]
    for a in range(n * n):
        i, j = a // n + 1, a % n + 1
        for b in range(a + 1, n * n):
            k, l = b // n + 1, b % n + 1
            terms = {}
            if j == k:
                terms[(i, l)] = terms.get((i, l), 0) + 1
            if l == i:
                terms[(k, j)] = terms.get((k, j), 0) - 1
            terms = {t: c for t, c in terms.items() if c}
            if not terms:
                continue
            rhs = ""
            for t, c in sorted(terms.items(), key=lambda x: index[x[0]]):
                name = f"E{t[0]}_{t[1]}"
                if not rhs:
                    rhs = ("-" if c < 0 else "") + name
                else:
                    rhs += (" - " if c < 0 else " + ") + name
            out.append(f"    [{names[a]}, {names[b]}] = {rhs};")
    out.append("}")
    out.append("system S on G { hamiltonian kinetic; }")
    return "\n".join(out) + "\n"


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: python3 benches/large_specs.py DIR")
    d = sys.argv[1]
    os.makedirs(d, exist_ok=True)
    e8 = subprocess.run(
        ["target/release/lie", "extend", "--algebra", "E8", "-"],
        input="algebra E8 = e(8);\n", capture_output=True, text=True, check=True,
    ).stdout
    with open(os.path.join(d, "e8.lie"), "w") as f:
        f.write(e8 + "system S on E8 { hamiltonian kinetic; }\n")
    with open(os.path.join(d, "gl32.lie"), "w") as f:
        f.write(gl(32))


if __name__ == "__main__":
    main()
