version: 1
description: engineer standing behind the robot reordering two towers and collecting the small loose blocks
scene: {file: scenes/towers_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: Take the top two blocks off the left tower and put them on the right tower, with the red one ending up above the yellow one.
    expect:
      places: [{object: 3, onto: 5}, {object: 2, onto: 3}]
      after: {rests_on: [[3, 5], [2, 3], [5, 4]], on_table: [1], held: null}
  - user: How many blocks are left in the left tower?
    expect: {says: "1", after: {on_table: [1]}}
  - user: Put the small blue block on the big blue one, and the orange block on top of that.
    expect:
      places: [{object: 7, onto: 1}, {object: 8, onto: 7}]
      after: {rests_on: [[7, 1], [8, 7]], held: null}
  - user: Now hand me the little green one and the little red one.
    expect:
      after: {in_front_of: [[9, 1], [6, 1], [9, 4], [6, 4]], moved: [6, 9]}
  - user: What's directly below the orange block?
    expect: {says: "blue", after: {rests_on: [[8, 7]]}}
