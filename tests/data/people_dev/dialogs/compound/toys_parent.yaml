version: 1
description: parent at the robot's right tidying toys - ball into the bowl, teddy handed over, ducks and legos moved
scene: {file: scenes/toys_right.json}
grounder: auto
policy: pomdp
turns:
  - user: put the red ball in the bowl and then give me the teddy
    expect:
      after: {rests_on: [[5, 4]], in_front_of: [[1, 4], [1, 2]], moved: [1, 5]}
  - user: both ducks behind the bowl please
    expect:
      after: {behind: [[2, 4], [3, 4]], moved: [2, 3], unmoved: [4], held: null}
  - user: now swap the two legos
    expect:
      after: {right_of: [[8, 9]], moved: [8, 9], held: null}
  - user: hmm no, undo that
    expect:
      after: {unmoved: [8, 9], left_of: [[8, 9]], held: null}
  - user: how many balls are still out on the table, not in the bowl?
    expect: {says: "2", after: {rests_on: [[5, 4]]}}
