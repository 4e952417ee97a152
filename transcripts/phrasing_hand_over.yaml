version: 1
description: >
  "hand me X and Y" and "can you give me both ..." put each object, one at a time, on a free spot
  at the person's edge of the reach (the person stands at the robot's right here), and so does a
  lone "give me X"; a picked object put down "near me" goes to the same edge.
scene: {file: scenes/phrasing_toys.json}
grounder: auto
policy: pomdp
turns:
  - user: hand me the yellow ball and the orange can
    expect: {after: {in_front_of: [[6, 1], [4, 2]], moved: [4, 6], held: null}}
  - user: can you give me both mugs
    expect: {after: {in_front_of: [[1, 5], [2, 5]], moved: [1, 2], held: null}}
  - user: give me the green lego
    expect: {after: {in_front_of: [[8, 9], [8, 3]], moved: [8], held: null}}
  - user: pick up the duck
    expect: {picks: 7, after: {held: 7}}
  - user: put it down near me
    expect: {says: "in front of you", after: {in_front_of: [[7, 5]], held: null}}
