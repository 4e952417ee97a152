version: 1
description: >
  Questions with relations answered in words, moving nothing: counts over a side relation,
  which object is closest, what is under or on top of a block, where an object is.
scene: {file: scenes/kitchen.json}
grounder: auto
policy: pomdp
turns:
  - user: which mug is closest to the duck?
    expect: {says: "red mug (1) is closest", after: {unmoved: [1, 2, 3, 4, 5, 6, 7, 8, 9]}}
  - user: put the green block on the red block
    expect: {places: {object: 5, onto: 6}}
  - user: what's on top of the red block?
    expect: {says: "green block (5)"}
  - user: what's under the green block?
    expect: {says: "red block (6)"}
  - user: how many mugs are there?
    expect: {says: "That's 2"}
  - user: where is the lego?
    expect: {says: "blue lego (9)"}
