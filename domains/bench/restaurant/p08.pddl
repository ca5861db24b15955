; s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: restaurant-o07-2  sha256: 760a7c851a0f45d0e6bd4e43eeeac75e1e7dfa07d7e6f40dcc67cc2d29c7c37e
; partition rank: 1  locations: 7  goal objects: 7
; costs: integer tenths of a second; pickup cost 50
; parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
(define (problem s3o_restaurant-k1)
  (:domain s3o_restaurant)
  (:objects
    l_l1 - location
    l_l2 - location
    l_l3 - location
    l_l4 - location
    l_l5 - location
    l_l6 - location
    l_start - location
    o_dish_1 - item
    o_dish_2 - item
    o_dish_3 - item
    o_dish_4 - item
    o_dish_5 - item
    o_dish_6 - item
    o_dish_7 - item
  )
  (:init
    (robot-at l_start)
    (at o_dish_1 l_l1)
    (at o_dish_2 l_l2)
    (at o_dish_3 l_l3)
    (at o_dish_4 l_l4)
    (at o_dish_5 l_l5)
    (at o_dish_6 l_l6)
    (at o_dish_7 l_l4)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 373)
    (= (travel l_l1 l_l3) 380)
    (= (travel l_l1 l_l4) 492)
    (= (travel l_l1 l_l5) 256)
    (= (travel l_l1 l_l6) 317)
    (= (travel l_l1 l_start) 346)
    (= (travel l_l2 l_l1) 373)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 384)
    (= (travel l_l2 l_l4) 341)
    (= (travel l_l2 l_l5) 377)
    (= (travel l_l2 l_l6) 357)
    (= (travel l_l2 l_start) 240)
    (= (travel l_l3 l_l1) 380)
    (= (travel l_l3 l_l2) 384)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 377)
    (= (travel l_l3 l_l5) 324)
    (= (travel l_l3 l_l6) 272)
    (= (travel l_l3 l_start) 388)
    (= (travel l_l4 l_l1) 492)
    (= (travel l_l4 l_l2) 341)
    (= (travel l_l4 l_l3) 377)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_l5) 483)
    (= (travel l_l4 l_l6) 422)
    (= (travel l_l4 l_start) 375)
    (= (travel l_l5 l_l1) 256)
    (= (travel l_l5 l_l2) 377)
    (= (travel l_l5 l_l3) 324)
    (= (travel l_l5 l_l4) 483)
    (= (travel l_l5 l_l5) 200)
    (= (travel l_l5 l_l6) 262)
    (= (travel l_l5 l_start) 355)
    (= (travel l_l6 l_l1) 317)
    (= (travel l_l6 l_l2) 357)
    (= (travel l_l6 l_l3) 272)
    (= (travel l_l6 l_l4) 422)
    (= (travel l_l6 l_l5) 262)
    (= (travel l_l6 l_l6) 200)
    (= (travel l_l6 l_start) 347)
    (= (travel l_start l_l1) 346)
    (= (travel l_start l_l2) 240)
    (= (travel l_start l_l3) 388)
    (= (travel l_start l_l4) 375)
    (= (travel l_start l_l5) 355)
    (= (travel l_start l_l6) 347)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_dish_1) (inhand o_dish_2) (inhand o_dish_3) (inhand o_dish_4) (inhand o_dish_5) (inhand o_dish_6) (inhand o_dish_7)))
  (:metric minimize (total-cost)))
