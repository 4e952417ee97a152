version: 1
description: >
  A conversation recorded by autosave (robochat --transcript FILE): each turn keeps the
  reply (`robot`, compared exactly on replay) and an `expect` block derived from what
  happened; the world digests were dropped from this copy so that physics tuning does not
  churn it.
recorded: 2026-12-12T08:54:43+0000
scene:
  version: 1
  user: front
  objects:
  - id: 1
    kind: block
    color: red
    size: large
    position: [0.5, 0.15, 0.03]
  - id: 2
    kind: block
    color: blue
    size: medium
    position: [0.5, -0.15, 0.025]
  - id: 3
    kind: block
    color: red
    size: small
    position: [0.62, 0.0, 0.02]
  - id: 4
    kind: block
    color: green
    size: large
    position: [0.38, 0.0, 0.03]
  - id: 5
    kind: block
    color: yellow
    size: medium
    position: [0.64, 0.22, 0.025]
  - id: 6
    kind: block
    color: green
    size: small
    position: [0.4, -0.26, 0.02]
grounder: adcg
policy: pomdp
turns:
- user: pick up the red block
  expect: {grounder: adcg, asks: true}
  robot: Do you mean the large red block?
- user: 'no'
  expect: {picks: 3}
  robot: I picked up the small red block (3).
- user: put it on the yellow block
  expect:
    grounder: adcg
    places: {object: 3, onto: 5}
  robot: I put the small red block (3) on the medium yellow block (5).
- {user: I'm standing behind you, robot: 'OK: you''re standing behind me, sharing my view.'}
# Turns 5-6 re-recorded on 2026-12-16: the red block now stands on the yellow one, level with it
# on the user's left, so ADCG ranks them alike and the robot asks (it had pointed at the yellow
# block, which the settled positions put a few millimetres further left).
- user: point at the block on my left
  expect: {grounder: adcg, asks: true}
  robot: Do you mean the small red block?
- {user: undo, robot: 'OK, forget my question. Undone: undid the place of 3 (red block) on 5 (yellow block).'}
- user: grab the blue block
  expect: {refuses: true}
  robot: I'm already holding the small red block (3) and can hold one thing at a time. Say 'put it down', 'put it back', or where to put it first.
- user: put it down
  expect:
    places:
      object: 3
      near: [0.6196, 0.0002, 0.02]
  robot: I put the small red block (3) down.
