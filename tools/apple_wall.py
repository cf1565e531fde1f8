"""Generates the apple fruit of the worked co-design example (models/examples/apple_wall_fruit.csv).

    python3 tools/apple_wall.py > crates/pickarm-core/models/examples/apple_wall_fruit.csv

A trellised apple wall (a tall-spindle / fruiting-wall orchard): trees 0.9 m apart
along the row, fruit 0.6 to 2.2 m above the ground, in a canopy 0.3 to 0.5 m deep, on
branches trained along the trellis wires; about 130 apples per tree (Fuji-SfM: 1455
apples on 11 Fuji trees, Gene-Mola et al. 2020, i.e. 132 per tree), half of them on the
face toward this aisle. The task is the 30 apples of one 0.6 m section of that face
(one platform stop).

World frame (mm), as in the other picking scenarios: x along the row; y across the
aisle, the trunk plane at y = 0 and this aisle at y > 0; z up from the ground. Each tree's branches sit on 6 tiers between
0.7 and 2.1 m, run +-0.45 m along the row from the trunk, and carry clusters of 1 to 4
apples hanging 30 to 80 mm below the branch; a branch sits 0 to the canopy's depth in
front of the trunk plane (the canopy depth is drawn per tree in 0.3-0.5 m, and a face
holds half of it). Seeded: the same file every run.
"""
import math
import random

SEED = 2026
TREE_SPACING = 900.0
TIERS = [700.0 + k * 280.0 for k in range(6)]  # 700 .. 2100 mm
SECTION = (-300.0, 300.0)  # the task's stretch of row (mm)
FRUIT = 30


def tree_face(rng, trunk_y):
    """The apples on the aisle face of one tree (about 65)."""
    depth = rng.uniform(300.0, 500.0) / 2.0  # half the canopy faces this aisle
    fruit = []
    for tier in TIERS:
        for side in (-1.0, 1.0):
            branch_x = rng.uniform(0.0, depth)  # in front of the trunk plane
            slope = rng.uniform(-0.15, 0.15)
            clusters = rng.randint(2, 3)
            for _ in range(clusters):
                along = rng.uniform(80.0, 450.0)
                for _ in range(rng.randint(1, 4)):
                    y = trunk_y + side * (along + rng.uniform(-40.0, 40.0))
                    z = tier + slope * along - rng.uniform(30.0, 80.0)
                    x = max(0.0, branch_x + rng.uniform(-40.0, 40.0))
                    if 600.0 <= z <= 2200.0:
                        fruit.append((x, y, z))
    return fruit


def main():
    rng = random.Random(SEED)
    fruit = []
    for trunk_y in (-TREE_SPACING, 0.0, TREE_SPACING):
        fruit.extend(tree_face(rng, trunk_y))
    section = [f for f in fruit if SECTION[0] <= f[1] <= SECTION[1]]
    section.sort(key=lambda f: (f[1], f[2]))
    if len(section) < FRUIT:
        raise SystemExit(f"only {len(section)} apples in the section")
    pick = sorted(rng.sample(range(len(section)), FRUIT))
    print("# Apples on a trellised wall, one 0.6 m section of the aisle face (tools/apple_wall.py, seed %d)" % SEED)
    print("# mm: x along the row, y across the aisle (trunk plane at 0, aisle at y > 0), z up")
    print("id,x,y,z")
    for n, k in enumerate(pick):
        across, along, z = section[k]
        print(f"apple{n + 1:02d},{along:.1f},{across:.1f},{z:.1f}")


if __name__ == "__main__":
    main()
