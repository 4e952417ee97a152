version: 1
description: "behind user, careful: balls into the bowl, mug swap, duck between mugs"
scene: {file: ../scenes/kitchen_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "Put every ball in the brown bowl."
    expect: {"after": {"rests_on": [[6, 5], [7, 5], [8, 5]], "unmoved": [1, 2, 3, 4, 5, 9], "held": null}}
  - user: "Swap the red mug and the blue mug."
    expect: {"after": {"left_of": [[2, 1]], "moved": [1, 2], "unmoved": [3, 4, 9]}}
  - user: "Then pick up the duck and place it between the red mug and the blue mug."
    expect: {"places": {"object": 4, "near": [0.4, 0.0]}, "after": {"left_of": [[2, 4], [4, 1]]}}
  - user: "How many mugs are on the table?"
    expect: {"says": "3"}
  - user: "Put the green can to the left of the white mug."
    expect: {"after": {"left_of": [[9, 3]], "unmoved": [3], "held": null}}
