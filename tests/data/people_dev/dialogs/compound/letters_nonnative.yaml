version: 1
description: non-native speaker at the robot's right making a letter tower and moving D, the cola and G
scene: {file: scenes/letters_right.json}
grounder: auto
policy: pomdp
turns:
  - user: Make a tower from A, B and C. A is at bottom, B on A, and C at the top.
    expect:
      places: [{object: 2, onto: 1}, {object: 3, onto: 2}]
      after: {rests_on: [[2, 1], [3, 2]], unmoved: [1], held: null}
  - user: Take the D and put it on left side of E, between E and the cola.
    expect:
      after: {left_of: [[4, 5]], right_of: [[4, 8]], on_table: [4], unmoved: [5, 8], held: null}
  - user: Now the cola, put it in front of the A B C tower please.
    expect:
      after: {in_front_of: [[8, 1]], moved: [8], unmoved: [1], held: null}
  - user: Also the G, give it to me, and the F put on top of C.
    expect:
      after: {rests_on: [[6, 3]], in_front_of: [[7, 5]], moved: [6, 7]}
  - user: How many letters there are in the tall tower now?
    expect: {says: "4", after: {rests_on: [[6, 3], [3, 2], [2, 1]]}}
