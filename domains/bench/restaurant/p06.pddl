; s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: restaurant-o05-3  sha256: 1dfa9b084152db01060005d7f677da6c0469905fcf1ff086e952873405ab66c1
; partition rank: 1  locations: 6  goal objects: 5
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
  )
  (:init
    (robot-at l_start)
    (at o_dish_1 l_l1)
    (at o_dish_2 l_l2)
    (at o_dish_3 l_l3)
    (at o_dish_4 l_l4)
    (at o_dish_5 l_l5)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 250)
    (= (travel l_l1 l_l3) 408)
    (= (travel l_l1 l_l4) 328)
    (= (travel l_l1 l_l5) 310)
    (= (travel l_l1 l_start) 315)
    (= (travel l_l2 l_l1) 250)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 426)
    (= (travel l_l2 l_l4) 338)
    (= (travel l_l2 l_l5) 288)
    (= (travel l_l2 l_start) 344)
    (= (travel l_l3 l_l1) 408)
    (= (travel l_l3 l_l2) 426)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 294)
    (= (travel l_l3 l_l5) 351)
    (= (travel l_l3 l_start) 292)
    (= (travel l_l4 l_l1) 328)
    (= (travel l_l4 l_l2) 338)
    (= (travel l_l4 l_l3) 294)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_l5) 258)
    (= (travel l_l4 l_start) 231)
    (= (travel l_l5 l_l1) 310)
    (= (travel l_l5 l_l2) 288)
    (= (travel l_l5 l_l3) 351)
    (= (travel l_l5 l_l4) 258)
    (= (travel l_l5 l_l5) 200)
    (= (travel l_l5 l_start) 275)
    (= (travel l_start l_l1) 315)
    (= (travel l_start l_l2) 344)
    (= (travel l_start l_l3) 292)
    (= (travel l_start l_l4) 231)
    (= (travel l_start l_l5) 275)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_dish_1) (inhand o_dish_2) (inhand o_dish_3) (inhand o_dish_4) (inhand o_dish_5)))
  (:metric minimize (total-cost)))
