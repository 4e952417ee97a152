version: 1
description: >
  Hurried and non-native word orders: the object named first ("the lego, move it next to ..."),
  "next of" and "behind of", and "back on their places" for the two objects moved last.
scene: {file: scenes/phrasing_toys.json}
grounder: auto
policy: pomdp
turns:
  - user: the green lego, move it next to the duck
    expect: {after: {next_to: [[8, 7]], held: null, unmoved: [1, 2, 3, 4, 5, 6, 7, 9]}}
  - user: and the purple lego put next of the white mug
    expect: {after: {next_to: [[9, 2]], held: null}}
  - user: sorry, put both of them back on their places
    expect: {after: {unmoved: [8, 9], held: null}}
  - user: now the duck put behind of the red mug
    expect: {after: {behind: [[7, 1]], moved: [7], held: null}}
