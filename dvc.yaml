# The pipeline. Each stage names its own module, the domain code and data it reads, and exactly
# the params keys it reads. `execution.*` is left out everywhere: outputs are byte-identical
# whatever the number of workers or the backend.
stages:
  # params.yaml as a whole (every section, unknown ones included) before any stage removes or
  # rewrites an output: a broken rule stops `dvc repro` here (see stages/check.py).
  check:
    cmd: python -m stages.check
    deps:
      - stages/check.py
      - stages/common.py
      - pipeline/interrupt.py
      - pipeline/llm/redact.py
      - schemas/base.py
      - stages/__init__.py
      - pipeline/config.py
      - pipeline/registry.py
      - pipeline/paths.py
      - pipeline/io.py
      - prompts/describe/scene_types.yaml
    params:
      - params.yaml:
    outs:
      - artifacts/check/params.ok

  describe:
    cmd: python -m stages.describe
    deps:
      - stages/describe.py
      - stages/common.py
      - pipeline/interrupt.py
      - stages/__init__.py
      - pipeline/config.py
      - pipeline/registry.py
      - pipeline/seeding.py
      - pipeline/parquet.py
      - pipeline/io.py
      - schemas/base.py
      - pipeline/describe
      - pipeline/llm
      - pipeline/text
      - prompts/describe
      - schemas/description.py
      - pipeline/paths.py
      - pipeline/progress.py
      - artifacts/check/params.ok
    params:
      - seed
      - describe
    outs:
      - artifacts/descriptions/accepted.parquet
      - artifacts/descriptions/rejected.parquet
      - artifacts/descriptions/metrics.json  # every number of the stage (not a DVC metric)

  assets:
    cmd: python -m stages.assets
    deps:
      - stages/assets.py
      - stages/common.py
      - pipeline/interrupt.py
      - pipeline/llm/redact.py
      - stages/__init__.py
      - pipeline/config.py
      - pipeline/registry.py
      - pipeline/parquet.py
      - pipeline/io.py
      - pipeline/execution.py
      - pipeline/progress.py
      - pipeline/paths.py
      - pipeline/local_backend.py
      - pipeline/ray_backend.py
      - pipeline/ray_files.py
      - schemas/base.py
      - pipeline/assets
      - pipeline/scene/assets.py  # the library the stage writes, read back (factories)
      - prompts/assets/infinigen.yaml
      - prompts/assets/looked_wrong.yaml
      - requirements-infinigen.txt
      - infinigen-models.lock  # the raw models' bytes the committed build was made from
      - schemas/asset.py
      - schemas/rejection.py
      - artifacts/check/params.ok
    params:
      - assets
    outs:
      - artifacts/assets/index.parquet
      - artifacts/assets/models
      - artifacts/assets/textures  # <texture_id>.png and textures.parquet
      - artifacts/assets/rejected.parquet
      - artifacts/assets/sources.json
      - artifacts/assets/infinigen_sheet.png  # up to 60 Infinigen models, from the front
      - artifacts/assets/metrics.json  # every number of the stage (not a DVC metric)

  layout:
    cmd: python -m stages.layout
    deps:
      - stages/layout.py
      - pipeline/layout_task.py
      - stages/common.py
      - pipeline/interrupt.py
      - pipeline/llm/redact.py
      - stages/__init__.py
      - pipeline/config.py
      - pipeline/layout_run.py
      - pipeline/registry.py
      - pipeline/memo.py
      - pipeline/headline.py
      - pipeline/seeding.py
      - pipeline/parquet.py
      - pipeline/io.py
      - schemas/base.py
      - pipeline/layout
      - pipeline/pictures/house.py  # the houses' pictures: the top-down plan and the GLB
      - pipeline/pictures/house_files.py
      - pipeline/pictures/projection.py
      - pipeline/scene  # what the GLB is built from
      - prompts/objects
      - prompts/layout
      - schemas/house.py
      - schemas/catalogue.py
      - pipeline/grid.py
      - schemas/asset.py
      - pipeline/checkpoint.py
      - pipeline/geometry.py
      - prompts/paper.yaml
      - pipeline/paper.py
      - pipeline/paths.py
      - pipeline/progress.py
      - prompts/render/textures.yaml
      - schemas/description.py
      - schemas/grid.py
      - schemas/rejection.py
      - schemas/vocab.py
      - pipeline/llm/base.py  # layout.planner: llm (pipeline/layout/planner/)
      - pipeline/llm/cache.py
      - pipeline/llm/openai_client.py
      - artifacts/descriptions/accepted.parquet
      - artifacts/assets/index.parquet  # models matched to catalogue objects (layout.match)
      - artifacts/assets/models  # their flat places hold small objects
    params:
      - seed
      - layout
      - describe.n_houses
      - grid.cell_size_m
      - grid.min_room_cells
      - grid.step_over_m
      - sim.agent_radius_m
      - sim.agent_height_m
    outs:
      - artifacts/houses/houses.parquet
      - artifacts/houses/rejected.parquet
      - artifacts/houses/pictures
      - artifacts/houses/metrics.json  # every number of the stage (not a DVC metric)
    metrics:  # the few numbers `dvc exp show` and `dvc metrics diff` show (pipeline/headline.py)
      - artifacts/houses/headline.json

  grid:
    cmd: python -m stages.grid
    deps:
      - stages/grid.py
      - pipeline/grid_task.py
      - stages/common.py
      - pipeline/interrupt.py
      - pipeline/llm/redact.py
      - stages/__init__.py
      - pipeline/config.py
      - pipeline/grid_run.py
      - pipeline/registry.py
      - pipeline/memo.py
      - pipeline/seeding.py
      - pipeline/parquet.py
      - pipeline/io.py
      - schemas/base.py
      - pipeline/grid.py
      - pipeline/pictures/grid.py  # the grid pictures, over the house's top-down plan
      - pipeline/pictures/house.py
      - pipeline/pictures/projection.py
      - schemas/grid.py
      - pipeline/checkpoint.py
      - pipeline/geometry.py
      - pipeline/paths.py
      - pipeline/progress.py
      - schemas/description.py
      - schemas/house.py
      - schemas/rejection.py
      - schemas/vocab.py
      - artifacts/houses/houses.parquet
    params:
      - grid
      - sim.agent_radius_m
      - sim.agent_height_m
    outs:
      - artifacts/grid/grids.parquet
      - artifacts/grid/rejected.parquet
      - artifacts/grid/pictures
      - artifacts/grid/metrics.json  # every number of the stage (not a DVC metric)

  episodes:
    cmd: python -m stages.episodes
    deps:
      - stages/episodes.py
      - stages/common.py
      - pipeline/interrupt.py
      - pipeline/llm/redact.py
      - stages/__init__.py
      - pipeline/config.py
      - pipeline/episodes_run.py
      - pipeline/registry.py
      - pipeline/memo.py
      - pipeline/headline.py
      - pipeline/seeding.py
      - pipeline/parquet.py
      - pipeline/io.py
      - schemas/base.py
      - pipeline/episodes
      - pipeline/hf_shards.py  # the steps files, written as publish publishes them
      - pipeline/hf_features.py
      - pipeline/png.py
      - pipeline/planning.py
      - pipeline/sim
      - pipeline/grid.py
      - pipeline/scene  # the scene meshes the frames are rendered from
      - pipeline/pictures/episode.py
      - pipeline/pictures/grid.py
      - pipeline/pictures/house.py
      - pipeline/pictures/projection.py
      - prompts/render  # floor, wall and outside finishes of the textured frames
      - prompts/episodes  # the models that do not read as some of their names
      - schemas/episode.py
      - schemas/asset.py
      - pipeline/checkpoint.py
      - pipeline/geometry.py
      - prompts/objects
      - prompts/paper.yaml
      - pipeline/paper.py
      - pipeline/paths.py
      - pipeline/progress.py
      - schemas/catalogue.py
      - schemas/description.py
      - schemas/grid.py
      - schemas/house.py
      - schemas/rejection.py
      - schemas/vocab.py
      - artifacts/houses/houses.parquet
      - artifacts/grid/grids.parquet
      - artifacts/assets/index.parquet  # the library models the frames draw
      - artifacts/assets/models
      - artifacts/assets/textures  # floor and wall textures (sim.textures_dir)
    params:
      - seed
      - episodes
      - sim
    outs:
      - artifacts/episodes/episodes.parquet
      - artifacts/episodes/steps
      - artifacts/episodes/rejected.parquet
      - artifacts/episodes/pictures
      - artifacts/episodes/metrics.json  # every number of the stage (not a DVC metric)
    metrics:  # the few numbers `dvc exp show` and `dvc metrics diff` show (pipeline/headline.py)
      - artifacts/episodes/headline.json

  instruct:
    cmd: python -m stages.instruct
    deps:
      - stages/instruct.py
      - stages/common.py
      - pipeline/interrupt.py
      - pipeline/llm/redact.py
      - stages/__init__.py
      - pipeline/config.py
      - pipeline/registry.py
      - pipeline/seeding.py
      - pipeline/parquet.py
      - pipeline/io.py
      - schemas/base.py
      - pipeline/instruct
      - pipeline/hf_shards.py  # the steps files, one set per split
      - pipeline/hf_features.py
      - pipeline/grid.py
      - prompts/instruct
      - schemas/sample.py
      - schemas/grid.py
      - schemas/house.py  # imported by pipeline/grid.py
      - pipeline/geometry.py
      - pipeline/paths.py
      - pipeline/progress.py
      - schemas/description.py
      - schemas/episode.py
      - schemas/vocab.py
      - artifacts/episodes/episodes.parquet
      - artifacts/episodes/steps
      - artifacts/grid/grids.parquet
    params:
      - instruct
      - sim.step_m
    # The samples hold no frames: their images refer to artifacts/episodes/steps by path.
    outs:
      - artifacts/instruct/samples.parquet
      - artifacts/instruct/llava  # train.json, validation.json, test.json (LLaVA format)
      - artifacts/instruct/metrics.json  # every number of the stage (not a DVC metric)

  postprocess:
    cmd: python -m stages.postprocess
    deps:
      - stages/postprocess.py
      - stages/common.py
      - pipeline/interrupt.py
      - pipeline/llm/redact.py
      - stages/__init__.py
      - pipeline/config.py
      - pipeline/registry.py
      - pipeline/seeding.py
      - pipeline/parquet.py
      - pipeline/io.py
      - schemas/base.py
      - pipeline/postprocess.py
      - pipeline/headline.py
      - prompts/paper.yaml
      - pipeline/paper.py
      - pipeline/paths.py
      - pipeline/progress.py
      - schemas/rejection.py
      - schemas/sample.py
      - schemas/vocab.py
      - artifacts/instruct/samples.parquet
    params:
      - seed
      - postprocess
    # The samples pass their frame references through (no frames here either).
    outs:
      - artifacts/postprocess/samples.parquet
      - artifacts/postprocess/rejected.parquet
      - artifacts/postprocess/metrics.json  # every number of the stage (not a DVC metric)
    metrics:  # the few numbers `dvc exp show` and `dvc metrics diff` show (pipeline/headline.py)
      - artifacts/postprocess/headline.json

  eval:
    cmd: python -m stages.eval
    deps:
      - stages/eval.py
      - stages/common.py
      - pipeline/interrupt.py
      - pipeline/llm/redact.py
      - stages/__init__.py
      - pipeline/config.py
      - pipeline/registry.py
      - pipeline/memo.py
      - pipeline/headline.py
      - pipeline/seeding.py
      - pipeline/parquet.py
      - pipeline/io.py
      - schemas/base.py
      - pipeline/evaluate
      - pipeline/sim
      - pipeline/instruct
      - pipeline/grid.py
      - pipeline/planning.py
      - prompts/instruct
      - prompts/render
      - schemas/eval.py
      - schemas/asset.py
      - pipeline/geometry.py
      - pipeline/scene  # the scene meshes the frames are rendered from
      - prompts/objects
      - pipeline/llm/base.py
      - pipeline/llm/cache.py
      - pipeline/llm/openai_client.py
      - prompts/paper.yaml
      - pipeline/paper.py
      - pipeline/paths.py
      - pipeline/progress.py
      - schemas/catalogue.py
      - schemas/description.py
      - schemas/episode.py
      - schemas/grid.py
      - schemas/house.py
      - schemas/sample.py
      - schemas/vocab.py
      - artifacts/houses/houses.parquet
      - artifacts/grid/grids.parquet
      - artifacts/episodes/episodes.parquet
      - artifacts/assets/index.parquet  # library models drawn for objects
      - artifacts/assets/models
      - artifacts/assets/textures  # floor and wall textures (sim.textures_dir)
    params:
      - seed
      - eval.max_steps
      - eval.agents
      - eval.require_done
      - eval.unparsable_limit
      - sim
      - instruct.history_steps
      - instruct.history_images
      - instruct.variant
    outs:
      - artifacts/eval/oracle/episodes.parquet
      - artifacts/eval/random/episodes.parquet
      - artifacts/eval/oracle/metrics.json  # SR, SPL, SEL per split and category
      - artifacts/eval/random/metrics.json
    metrics:  # sr_random on test (pipeline/headline.py)
      - artifacts/eval/headline.json
    # Beside the paper's Random row. The PNG renders in `dvc plots show` with no network; the
    # JSON is drawn by vega, whose scripts `dvc plots show` loads from a CDN.
    plots:
      - artifacts/eval/plots/sr.png
      - artifacts/eval/plots/sr.json:
          x: pct
          y: label
          template: bar_horizontal
          title: SR, SPL and SEL per split (%), beside the paper's Random row

  publish:
    cmd: python -m stages.publish
    deps:
      - stages/publish.py
      - stages/common.py
      - pipeline/interrupt.py
      - pipeline/llm/redact.py
      - stages/__init__.py
      - pipeline/config.py
      - pipeline/registry.py
      - pipeline/memo.py
      - pipeline/seeding.py
      - pipeline/parquet.py
      - pipeline/io.py
      - schemas/base.py
      - pipeline/publish
      - pipeline/hf_shards.py
      - pipeline/hf_features.py
      - pipeline/frames.py
      - pipeline/pictures/house.py  # a top-down plan when layout wrote no picture
      - pipeline/pictures/projection.py
      - pipeline/scene/assets.py
      - pipeline/scene/catalogue.py
      - pipeline/scene/library.py
      - pipeline/scene/meshes.py
      - pipeline/manifest.py
      - schemas/asset.py
      - pipeline/geometry.py
      - prompts/objects
      - prompts/paper.yaml
      - pipeline/paper.py
      - pipeline/paths.py
      - pipeline/progress.py
      - schemas/catalogue.py
      - schemas/description.py
      - schemas/episode.py
      - schemas/house.py
      - schemas/sample.py
      - schemas/vocab.py
      - artifacts/descriptions/metrics.json
      - artifacts/houses/houses.parquet
      - artifacts/assets/index.parquet  # the card credits the models' creators
      - artifacts/assets/textures
      - artifacts/assets/sources.json  # the manifest records the sources' checksums
      - artifacts/houses/pictures
      - artifacts/houses/metrics.json
      - artifacts/grid/metrics.json
      - artifacts/episodes/episodes.parquet
      - artifacts/episodes/steps  # the steps config, and the frames sft and sft_full embed
      - artifacts/episodes/pictures
      - artifacts/episodes/metrics.json
      - artifacts/instruct/samples.parquet
      - artifacts/instruct/metrics.json
      - artifacts/postprocess/samples.parquet
      - artifacts/postprocess/metrics.json
    # The manifest and card record a hash of every section that shapes the published files
    # (all but execution and eval), so all of them are declared.
    params:
      - seed
      - describe
      - assets
      - layout
      - sim
      - grid
      - episodes
      - instruct
      - postprocess
      - publish
    outs:
      - artifacts/publish
      # Outside artifacts/publish: that directory is one output, and a metric or plot file
      # cannot sit inside another output.
      - artifacts/publish_metrics.json  # every number of the stage (not a DVC metric)
    plots:
      - artifacts/publish_plots/actions.json:
          x: share_pct
          y: label
          template: bar_horizontal
          title: Action distribution before and after post-processing (%)
      - artifacts/publish_plots/scene_types.json:
          x: houses
          y: scene_type
          template: bar_horizontal_sorted
          title: Top scene types under each category
      - artifacts/publish_plots/target_types.json:
          x: episodes
          y: target_type
          template: bar_horizontal_sorted
          title: Most common target types
      - artifacts/publish_plots/path_length.json:
          x: episodes
          y: path_length_m
          template: bar_horizontal
          title: Shortest-path length (m)

# The card's pictures of the same data (artifacts/publish/images/, inside publish's output), for
# `dvc plots show` with no network: an image plot is an <img>, the vega plots above need their
# scripts from a CDN.
plots:
  - artifacts/publish/images/plot-actions.png
  - artifacts/publish/images/plot-scene-types.png
  - artifacts/publish/images/plot-target-types.png
  - artifacts/publish/images/plot-path-length.png
