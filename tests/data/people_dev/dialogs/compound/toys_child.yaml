version: 1
description: "a child with balls, bowls and ducks (user in front): balls in bowls, hand-over, put everything back"
scene: {file: scenes/toys.json}
grounder: auto
policy: pomdp
turns:
  - user: put the red ball and the blue ball in the white bowl
    expect: {after: {rests_on: [[1, 6], [2, 6]], unmoved: [6]}}
  - user: and the green ball in the black bowl
    expect: {after: {rests_on: [[3, 7], [1, 6], [2, 6]]}}
  - user: how many balls r in the white bowl
    expect: {says: "2"}
  - user: give me the little duck
    expect: {after: {moved: [5], held: null, in_front_of: [[5, 7]], unmoved: [4]}}
  - user: put the big duck behind the white bowl
    expect: {after: {moved: [4], behind: [[4, 6]], on_table: [4]}}
  - user: now put everything back the way it was
    expect: {after: {unmoved: [1, 2, 3, 4, 5, 6, 7, 8], held: null}}
