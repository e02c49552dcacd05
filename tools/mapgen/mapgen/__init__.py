"""sil_mapgen: scenario YAMLs of a family of arenas from a seed.

The families (corridor, maze, rooms, open, home-obstacles) are in
families.py, the object-clearance check that makes every map solvable in
clearance.py, the YAML writer in scenario.py and the command in cli.py.
See docs/mapgen.md.
"""
