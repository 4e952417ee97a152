version: 1
description: "front user: objects named by their labels, swaps and counts"
scene: {file: ../scenes/labels_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "swap the dad mug and the mom mug"
    expect: {"after": {"left_of": [[7, 6]], "moved": [6, 7], "unmoved": [1, 2, 3, 4, 5]}}
  - user: "put the coke on the right of the fanta"
    expect: {"after": {"right_of": [[1, 3]], "unmoved": [2, 3]}}
  - user: "how many cans are to the left of the fanta now?"
    expect: {"says": "1"}
  - user: "put block A on block B"
    expect: {"places": {"object": 9, "onto": 10}}
  - user: "now put the milk where the coke was at the start"
    expect: {"places": {"object": 5, "near": [0.45, -0.2]}}
  - user: "cheers. hand me the sprite"
    expect: {"after": {"moved": [2], "in_front_of": [[2, 4], [2, 6]]}}
