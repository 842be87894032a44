#!/usr/bin/python3
"""A LIGGGHTS pair dump as an interactions CSV for `pendular sff`.

    liggghts_pair_dump_to_interactions.py DUMP DATA OUT.csv

DUMP: a `dump local` of `compute ID all pair/gran/local pos id force`, i.e. the columns
x1 y1 z1 x2 y2 z2 id1 id2 periodic fx fy fz (the force on atom 1 from atom 2 [N]; the
last timestep in the file is used). DATA: the LAMMPS/LIGGGHTS data file of the same
state (atom_style granular: id type diameter density x y z ...), for the radii, the
number of particles and the volume (its box, which the walls of a Pendular scene
enclose). Every entry is a contact (fw = 0: a dry code); particle ids become indices
0..N-1 in the order of the data file. Walls are not in a pair dump: the state's
internal stress is then the particle-particle part of Eq. (4).
"""
import sys


def fail(message):
    print(f"liggghts_pair_dump_to_interactions.py: {message}", file=sys.stderr)
    sys.exit(2)


def read_data(path):
    with open(path) as f:
        lines = f.read().splitlines()
    box, radius, order = {}, {}, []
    atoms = None
    for k, line in enumerate(lines):
        parts = line.split()
        if len(parts) >= 4 and parts[2] + parts[3] in ("xloxhi", "yloyhi", "zlozhi"):
            box[parts[2][0]] = (float(parts[0]), float(parts[1]))
        if line.strip().startswith("Atoms"):
            atoms = k + 1
    if atoms is None or len(box) != 3:
        fail(f"{path} is not a data file with a box and an Atoms section")
    for line in lines[atoms:]:
        parts = line.split()
        if not parts:
            if order:
                break
            continue
        if not parts[0].lstrip("-").isdigit():
            break
        atom_id = int(parts[0])
        radius[atom_id] = float(parts[2]) / 2
        order.append(atom_id)
    volume = 1.0
    for a in "xyz":
        volume *= box[a][1] - box[a][0]
    return radius, {atom_id: k for k, atom_id in enumerate(order)}, volume


def read_dump(path):
    with open(path) as f:
        lines = f.read().splitlines()
    starts = [k for k, l in enumerate(lines) if l.startswith("ITEM: ENTRIES")]
    if not starts:
        fail(f"{path} has no 'ITEM: ENTRIES' section; expected a LIGGGHTS dump local")
    rows = []
    for line in lines[starts[-1] + 1:]:
        if line.startswith("ITEM:"):
            break
        parts = line.split()
        if len(parts) < 12:
            fail(f"{path}: an entry has {len(parts)} columns; expected x1 y1 z1 x2 y2 z2 id1 id2 periodic fx fy fz")
        rows.append(parts)
    return rows


def main():
    if len(sys.argv) != 4:
        fail("usage: liggghts_pair_dump_to_interactions.py DUMP DATA OUT.csv")
    dump, data, out = sys.argv[1:]
    radius, index, volume = read_data(data)
    rows = read_dump(dump)
    with open(out, "w") as f:
        f.write(f"# converted from the LIGGGHTS pair dump {dump} and the data file {data}\n")
        f.write(f"# V = {volume!r}\n# N = {len(index)}\n")
        f.write("i,j,xi,yi,zi,xj,yj,zj,ri,rj,in_contact,fcx,fcy,fcz,fwx,fwy,fwz\n")
        for r in rows:
            id1, id2 = int(float(r[6])), int(float(r[7]))
            if id1 not in index or id2 not in index:
                fail(f"atom {id1 if id1 not in index else id2} of the dump is not in {data}")
            cells = [index[id1], index[id2]] + r[0:6] + [repr(radius[id1]), repr(radius[id2]), 1] + r[9:12] + [0, 0, 0]
            f.write(",".join(str(c) for c in cells) + "\n")
    print(f"{out}: {len(rows)} contacts, N = {len(index)}, V = {volume:.6g} m^3")


if __name__ == "__main__":
    main()
