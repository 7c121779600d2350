"""Exports for games and animation pipelines: baked sprite sheets, turntables, batches.

* ``bake.bake_document`` / ``bake.bake_file``: colour, albedo, normal and depth sprite sheets in one
  layout, with a JSON manifest (``manifest``), for every direction and animation frame.
* ``turntable.render_turntable`` / ``turntable.turntable_file``: the model orbiting, as
  GIF, APNG or a PNG sequence (``animation``).
* ``batch.run_batch``: one export over several models in parallel processes.

Every export takes a ``progress(done, total) -> bool`` callback (False cancels) and renders
through the GL context current in its thread or process.
"""
