version: 1
description: "front user: stack reds by size, greens into the bowl, count"
scene: {file: ../scenes/rows_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "could you stack the red blocks for me? biggest one at the bottom please"
    expect: {"after": {"rests_on": [[2, 1], [3, 2]], "held": null, "unmoved": [4, 5, 6, 7, 8, 9]}}
  - user: "lovely, now pop the blue one on top of that tower"
    expect: {"places": {"object": 4, "onto": 3}, "after": {"rests_on": [[2, 1], [3, 2], [4, 3]]}}
  - user: "how many green blocks are there?"
    expect: {"says": "3", "after": {"unmoved": [5, 6, 7, 8]}}
  - user: "ok move all the green ones into the bowl please"
    expect: {"after": {"rests_on": [[5, 9], [6, 9], [7, 9]], "unmoved": [8, 9], "held": null}}
  - user: "so what's left in the back row now?"
    expect: {"says": "yellow"}
  - user: "and could you put the yellow block where the blue one used to be"
    expect: {"places": {"object": 8, "near": [0.64, 0.19]}}
