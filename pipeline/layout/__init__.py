"""The layout stage's domain code: a house (floor plan, openings, walls, objects) from a
description, and its statistics. The meshes it is drawn with are pipeline/scene/."""
