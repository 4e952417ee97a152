version: 1
description: >
  Printed labels are names inside commands and plans: "the 4" and "the 9" are blocks, not a
  count; "the tom mug" as a later step's landmark is that mug, not the white mug named before;
  "put X on Y" (capital letters that are labels), "gran's mug", "the lipton" as objects,
  landmarks and destinations.
scene: {file: scenes/labels_names.json}
grounder: auto
policy: pomdp
turns:
  - user: put the 4 on the 9
    expect: {places: {object: 7, onto: 8}, after: {rests_on: [[7, 8]], held: null}}
  - user: put the pepsi can next to the gran mug, then put the lipton next to the tom mug
    expect: {picks: [3, 4], after: {next_to: [[3, 1], [4, 2]], held: null}}
  - user: put X on Y
    expect: {places: {object: 5, onto: 6}, after: {rests_on: [[5, 6]]}}
  - user: undo
    expect: {says: "Undone", after: {on_table: [5, 6]}}
  - user: move gran's mug next to the duck and the 4 next to tom's mug
    expect: {picks: [1, 7], after: {next_to: [[1, 9], [7, 2]], on_table: [8], held: null}}
