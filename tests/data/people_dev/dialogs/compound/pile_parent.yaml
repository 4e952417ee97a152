version: 1
description: parent at the robot's left splitting up a group of blocks, handing things over and putting one back
scene: {file: scenes/pile_left.json}
grounder: auto
policy: pomdp
turns:
  - user: put the red one on the white block and the rest of that little group next to the duck
    expect:
      after: {rests_on: [[1, 6]], next_to: [[2, 7], [3, 7]], on_table: [2, 3], held: null}
  - user: and give me the orange one off the yellow block
    expect:
      after: {in_front_of: [[5, 2], [5, 3], [5, 7]], on_table: [4], moved: [5]}
  - user: now stack the blue and the green ones on the yellow block, blue first
    expect:
      places: [{object: 2, onto: 4}, {object: 3, onto: 2}]
      after: {rests_on: [[2, 4], [3, 2]], held: null}
  - user: put the red block back where it was, then give me the duck
    expect:
      after: {unmoved: [1], on_table: [1], in_front_of: [[7, 1]], moved: [7]}
