"""Exports of the built houses and episodes in other tools' formats: `thor` (the AI2-THOR /
ProcTHOR house JSON) and `habitat` (habitat-lab's ObjectNav episodes with GLB scenes)."""
