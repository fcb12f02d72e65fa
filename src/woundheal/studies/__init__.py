"""Studies of the model itself, each a set of workflow steps outside the paper's figures:
:mod:`.accuracy` (speed against accuracy per resolution knob), :mod:`.scenes` (what recording
costs, and the model reductions a claim's tolerance allows), :mod:`.extremes` (every grid corner
run in full), :mod:`.calibration` (the open choices, scored on the anchor claims only, with
:mod:`.anchor_runs`; and C03 on the figures' seeds) and :mod:`.evolver` (Surface Evolver as an
independent oracle for the cell energy). Results: docs/accuracy.md, docs/model.md.
"""
