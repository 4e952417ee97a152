version: 1
description: >
  One undo takes back one whole instruction (a pick-and-place is two arm actions);
  undo with nothing left says so; reset restores the table.
scene: {file: scenes/blocks_six.json}
grounder: adcg
policy: pomdp
turns:
  - user: put the blue block on the yellow block
    expect: {picks: 2, places: {object: 2, onto: 5}}
  - user: undo
    expect: {says: "undone"}
  - user: undo
    expect: {refuses: true, says: "nothing to undo"}
  - user: pick up the large red block
    expect: {picks: 1}
  - user: reset
    expect: {says: "back as it was"}
  - user: pick up the blue block
    expect: {picks: 2}
