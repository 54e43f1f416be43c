# Everything the dataset card says that is not computed from the run.
pretty_name: DivScene-style open-vocabulary object navigation (divscene build)
language: [en]
task_categories: [robotics, image-text-to-text]
tags: [embodied-ai, object-navigation, open-vocabulary, instruction-tuning, synthetic, divscene]

configs:
  houses: "One row per house: summary columns and the whole house (rooms, walls, doors, windows, objects) as JSON in `house_json`."
  episodes: "One row per shortest-path episode: target, start and goal poses, the action sequence and the grid path."
  steps: "One row per step of every episode: the agent's pose, the action it takes and the egocentric frame (`image`)."
  sft: "Instruction-tuning samples after post-processing (MoveAhead downsampling, conflict removal): chat `messages` and the frames in `images`, in the order of the image parts."
  sft_full: "The same samples before post-processing: one per step of every episode."

# Params shown in the card's summary table: (dotted key, label).
params_summary:
  - [seed, run seed]
  - [describe.n_houses, houses asked for]
  - [describe.llm.backend, description backend]
  - [describe.llm.model, description model]
  - [describe.rouge_threshold, ROUGE-L duplicate threshold]
  - [layout.mean_rooms, mean rooms per house]
  - [layout.mean_room_m2, mean room size (m²)]
  - [layout.objects_per_m2, objects per m²]
  - [layout.split.test_scene_types, test scene types]
  - [layout.split.valid_houses, validation houses]
  - [sim.renderer, renderer]
  - [sim.width, frame width (px)]
  - [sim.height, frame height (px)]
  - [sim.fov_deg, field of view (°)]
  - [sim.horizon_deg, camera horizon (°)]
  - [grid.cell_size_m, grid cell (m)]
  - [episodes.per_train_house, episodes per train house]
  - [episodes.per_eval_house, episodes per evaluation house]
  - [episodes.min_steps, min start-goal grid steps]
  - [episodes.max_steps, max start-goal grid steps]
  - [episodes.image_format, frame format]
  - [instruct.variant, instruction variant]
  - [instruct.history_steps, history steps (text)]
  - [instruct.history_images, history images]
  - [postprocess.moveahead_keep, MoveAhead kept]
  - [publish.shard_size_mb, shard size (MB)]

# The paper's numbers come from prompts/paper.yaml (pipeline/paper.py).
# Stage metrics shown in the card, in pipeline order: (stage directory, title).
stage_metrics:
  - [descriptions, describe]
  - [houses, layout]
  - [grid, grid]
  - [episodes, episodes]
  - [instruct, instruct]
  - [postprocess, postprocess]
