version: 1
description: "right user, careful: relative placements, put back, two moves in one sentence"
scene: {file: ../scenes/toys_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "Move the teddy to the right of the big duck."
    expect: {"after": {"right_of": [[1, 2]], "moved": [1], "unmoved": [2]}}
  - user: "Put the red ball on the far side of the bowl."
    expect: {"after": {"behind": [[5, 4]], "on_table": [5], "moved": [5], "unmoved": [4]}}
  - user: "Pick up the big duck, then put it down next to the pink bottle."
    expect: {"after": {"next_to": [[2, 8]], "moved": [2], "unmoved": [8], "held": null}}
  - user: "Now put it back."
    expect: {"places": {"object": 2, "near": [0.4, -0.1]}}
  - user: "Put the green ball in the bowl and the bottle beside the teddy."
    expect: {"after": {"rests_on": [[6, 4]], "next_to": [[8, 1]], "held": null}}
