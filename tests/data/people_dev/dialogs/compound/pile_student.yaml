version: 1
description: student at the robot's left stacking a small group of blocks onto a short tower, then moving blocks and swapping two toys
scene: {file: scenes/pile_left.json}
grounder: auto
policy: pomdp
turns:
  - user: stack the blocks from the little group on top of the orange block - red first, then blue, then green
    expect:
      places: [{object: 1, onto: 5}, {object: 2, onto: 1}, {object: 3, onto: 2}]
      after: {rests_on: [[1, 5], [2, 1], [3, 2], [5, 4]], held: null}
  - user: how many blocks tall is that tower now?
    expect: {says: "5", after: {rests_on: [[3, 2]]}}
  - user: take the top two off and put them both on the white block, with the green one lowest
    expect:
      places: [{object: 3, onto: 6}, {object: 2, onto: 3}]
      after: {rests_on: [[3, 6], [2, 3], [1, 5]], held: null}
  - user: what's sitting right on the white block?
    expect: {says: "green", after: {rests_on: [[3, 6]]}}
  - user: cool, now swap the duck and the ball
    expect:
      after: {in_front_of: [[7, 8]], right_of: [[7, 8]], moved: [7, 8], held: null}
