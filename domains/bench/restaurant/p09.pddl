; s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: restaurant-o07-3  sha256: 9444c66b9e9c6bdf94d85a951c572aaf93c64473f581f2a095719ff05b79e970
; partition rank: 1  locations: 6  goal objects: 7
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
    (at o_dish_3 l_l2)
    (at o_dish_4 l_l3)
    (at o_dish_5 l_l3)
    (at o_dish_6 l_l4)
    (at o_dish_7 l_l5)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 469)
    (= (travel l_l1 l_l3) 289)
    (= (travel l_l1 l_l4) 336)
    (= (travel l_l1 l_l5) 364)
    (= (travel l_l1 l_start) 231)
    (= (travel l_l2 l_l1) 469)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 437)
    (= (travel l_l2 l_l4) 398)
    (= (travel l_l2 l_l5) 343)
    (= (travel l_l2 l_start) 448)
    (= (travel l_l3 l_l1) 289)
    (= (travel l_l3 l_l2) 437)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 249)
    (= (travel l_l3 l_l5) 331)
    (= (travel l_l3 l_start) 277)
    (= (travel l_l4 l_l1) 336)
    (= (travel l_l4 l_l2) 398)
    (= (travel l_l4 l_l3) 249)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_l5) 296)
    (= (travel l_l4 l_start) 325)
    (= (travel l_l5 l_l1) 364)
    (= (travel l_l5 l_l2) 343)
    (= (travel l_l5 l_l3) 331)
    (= (travel l_l5 l_l4) 296)
    (= (travel l_l5 l_l5) 200)
    (= (travel l_l5 l_start) 343)
    (= (travel l_start l_l1) 231)
    (= (travel l_start l_l2) 448)
    (= (travel l_start l_l3) 277)
    (= (travel l_start l_l4) 325)
    (= (travel l_start l_l5) 343)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_dish_1) (inhand o_dish_2) (inhand o_dish_3) (inhand o_dish_4) (inhand o_dish_5) (inhand o_dish_6) (inhand o_dish_7)))
  (:metric minimize (total-cost)))
