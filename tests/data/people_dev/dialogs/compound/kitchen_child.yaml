version: 1
description: "a child on a crowded counter: teddy in bowl, hand-over, mugs lined up at the back, swap"
scene: {file: scenes/kitchen.json}
grounder: auto
policy: pomdp
turns:
  - user: put the little pink teddy in the blue bowl and then give me the yellow ball
    expect: {after: {rests_on: [[8, 5]], moved: [6], held: null}}
  - user: whats in the bowl
    expect: {says: "teddy"}
  - user: now put all the mugs in a line at the back
    expect: {after: {moved: [1, 10], behind: [[1, 3], [10, 3], [4, 3], [1, 9], [10, 9]]}}
  - user: put the white mug back
    expect: {after: {unmoved: [1]}}
  - user: swap the 2 bottles
    expect: {after: {moved: [2, 9], left_of: [[9, 2]]}}
