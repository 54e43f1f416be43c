"""Constraint-based placement in the spirit of Holodeck: each object is solved by scoring a set
of candidate poses (a grid, wall slots, corners, slots around its relation's target) under hard
constraints, best first.

Hard constraints: inside the room's walls; no 2D footprint overlap (all yaws are multiples of 90
degrees, so footprints are axis-aligned boxes and the tests are vectorised over candidates); door
clearance boxes kept free; tall objects not in front of windows; fronts of cabinets, shelves and
the like kept clear; the floor coverage limit; and the free floor (for an agent of
the Body's radius, with PATH_MARGIN_M to spare) staying one piece that reaches every door, checked
with shapely for the chosen pose. Soft constraints, scored: the catalogue relation (around, near,
far_from, in_front_of, facing, beside, aligned), the placement kind (against a wall, in a corner,
in the middle), spreading out, and a seeded jitter.

Order: floor objects (relation targets first, named and large ones early), then wall objects
(on the walls' inner faces, clear of doors, windows and tall furniture), then small objects on
the surfaces that hold them.
"""
