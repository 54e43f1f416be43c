"""Holodeck's planner for users with a model (`layout.planner: llm`): a language model chooses
the floor plan (room types and rectangles), each room's materials, objects (names, sizes in cm,
counts, what stands on what) and placement constraints, one prompt per step
(prompts/layout/planner/); every answer is validated item by item, and what it gets wrong is
rejected with its reason and filled from the catalogue."""
