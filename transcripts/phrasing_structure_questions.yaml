version: 1
description: >
  Counting questions whose landmark is a structure or a kind: cans to the side of a tower (as the
  person behind the table sees it), "in front of" read before "in", what stands directly under a
  block, and the objects still standing on the table itself.
scene: {file: scenes/phrasing_blocks.json}
grounder: auto
policy: pomdp
turns:
  - user: stack the three small blocks
    expect: {after: {on_table: [1, 5, 6, 7, 8], held: null}}
  - user: how many cans are to the right of the tower?
    expect: {says: "That's 2", after: {unmoved: [1, 5, 6, 7, 8]}}
  - user: how many cans are to the left of the tower?
    expect: {says: "None"}
  - user: how many blocks are in front of the red can?
    expect: {says: "None"}
  - user: how many blocks are still standing on the table?
    expect: {says: "That's 4"}
