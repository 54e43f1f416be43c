"""Text utilities shared by the description stages (`rouge`: the ROUGE-L near-duplicate filter)."""
