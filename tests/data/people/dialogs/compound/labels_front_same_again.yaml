version: 1
description: "front user: drop cans in the bowl, do the same, two-part command"
scene: {file: ../scenes/labels_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "put the dad mug in front of the evian bottle"
    expect: {"after": {"in_front_of": [[6, 4]], "moved": [6], "unmoved": [4]}}
  - user: "grab the fanta and drop it in the bowl"
    expect: {"after": {"rests_on": [[3, 8]], "held": null}}
  - user: "do the same with the sprite"
    expect: {"places": {"object": 2, "onto": 8}, "after": {"rests_on": [[2, 8], [3, 8]]}}
  - user: "how many cans are still on the table?"
    expect: {"says": "1"}
  - user: "put block B on block A, then the mom mug next to them"
    expect: {"after": {"rests_on": [[10, 9]], "next_to": [[7, 9]], "held": null}}
