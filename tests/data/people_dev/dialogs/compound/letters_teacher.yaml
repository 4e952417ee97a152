version: 1
description: teacher at the robot's right reversing a row of letter blocks and rebuilding with the lettered tower
scene: {file: scenes/letters_right.json}
grounder: auto
policy: pomdp
turns:
  - user: Swap A and D, then swap B and C.
    expect:
      after: {left_of: [[4, 3], [3, 2], [2, 1]], moved: [1, 2, 3, 4], rests_on: [[7, 6], [6, 5]], held: null}
  - user: Take G off the tower and stand it next to the cola can.
    expect:
      after: {next_to: [[7, 8]], on_table: [7], rests_on: [[6, 5]], held: null}
  - user: Good. Now put F on D and then G on top of F.
    expect:
      places: [{object: 6, onto: 4}, {object: 7, onto: 6}]
      after: {rests_on: [[6, 4], [7, 6]], on_table: [4, 5], held: null}
  - user: How many blocks are standing directly on the table now?
    expect: {says: "5", after: {on_table: [1, 2, 3, 4, 5]}}
  - user: Put the cola can just behind E, and after that put A on E.
    expect:
      after: {behind: [[8, 5]], rests_on: [[1, 5]], moved: [8], held: null}
