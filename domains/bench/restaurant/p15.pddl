; s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: restaurant-o12-3  sha256: fd9efbcdf83eb6cc7d9fc42a64ab9fa2d627f0546718d582869eae7cb428af0f
; partition rank: 1  locations: 9  goal objects: 12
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
    l_l7 - location
    l_l8 - location
    l_start - location
    o_dish_1 - item
    o_dish_10 - item
    o_dish_11 - item
    o_dish_12 - item
    o_dish_2 - item
    o_dish_3 - item
    o_dish_4 - item
    o_dish_5 - item
    o_dish_6 - item
    o_dish_7 - item
    o_dish_8 - item
    o_dish_9 - item
  )
  (:init
    (robot-at l_start)
    (at o_dish_1 l_l1)
    (at o_dish_10 l_l8)
    (at o_dish_11 l_l2)
    (at o_dish_12 l_l4)
    (at o_dish_2 l_l2)
    (at o_dish_3 l_l3)
    (at o_dish_4 l_l4)
    (at o_dish_5 l_l5)
    (at o_dish_6 l_l2)
    (at o_dish_7 l_l6)
    (at o_dish_8 l_l6)
    (at o_dish_9 l_l7)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 465)
    (= (travel l_l1 l_l3) 429)
    (= (travel l_l1 l_l4) 384)
    (= (travel l_l1 l_l5) 237)
    (= (travel l_l1 l_l6) 318)
    (= (travel l_l1 l_l7) 377)
    (= (travel l_l1 l_l8) 275)
    (= (travel l_l1 l_start) 399)
    (= (travel l_l2 l_l1) 465)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 236)
    (= (travel l_l2 l_l4) 323)
    (= (travel l_l2 l_l5) 458)
    (= (travel l_l2 l_l6) 384)
    (= (travel l_l2 l_l7) 335)
    (= (travel l_l2 l_l8) 402)
    (= (travel l_l2 l_start) 284)
    (= (travel l_l3 l_l1) 429)
    (= (travel l_l3 l_l2) 236)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 359)
    (= (travel l_l3 l_l5) 421)
    (= (travel l_l3 l_l6) 374)
    (= (travel l_l3 l_l7) 372)
    (= (travel l_l3 l_l8) 366)
    (= (travel l_l3 l_start) 248)
    (= (travel l_l4 l_l1) 384)
    (= (travel l_l4 l_l2) 323)
    (= (travel l_l4 l_l3) 359)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_l5) 347)
    (= (travel l_l4 l_l6) 265)
    (= (travel l_l4 l_l7) 212)
    (= (travel l_l4 l_l8) 312)
    (= (travel l_l4 l_start) 356)
    (= (travel l_l5 l_l1) 237)
    (= (travel l_l5 l_l2) 458)
    (= (travel l_l5 l_l3) 421)
    (= (travel l_l5 l_l4) 347)
    (= (travel l_l5 l_l5) 200)
    (= (travel l_l5 l_l6) 282)
    (= (travel l_l5 l_l7) 341)
    (= (travel l_l5 l_l8) 266)
    (= (travel l_l5 l_start) 393)
    (= (travel l_l6 l_l1) 318)
    (= (travel l_l6 l_l2) 384)
    (= (travel l_l6 l_l3) 374)
    (= (travel l_l6 l_l4) 265)
    (= (travel l_l6 l_l5) 282)
    (= (travel l_l6 l_l6) 200)
    (= (travel l_l6 l_l7) 259)
    (= (travel l_l6 l_l8) 252)
    (= (travel l_l6 l_start) 345)
    (= (travel l_l7 l_l1) 377)
    (= (travel l_l7 l_l2) 335)
    (= (travel l_l7 l_l3) 372)
    (= (travel l_l7 l_l4) 212)
    (= (travel l_l7 l_l5) 341)
    (= (travel l_l7 l_l6) 259)
    (= (travel l_l7 l_l7) 200)
    (= (travel l_l7 l_l8) 304)
    (= (travel l_l7 l_start) 344)
    (= (travel l_l8 l_l1) 275)
    (= (travel l_l8 l_l2) 402)
    (= (travel l_l8 l_l3) 366)
    (= (travel l_l8 l_l4) 312)
    (= (travel l_l8 l_l5) 266)
    (= (travel l_l8 l_l6) 252)
    (= (travel l_l8 l_l7) 304)
    (= (travel l_l8 l_l8) 200)
    (= (travel l_l8 l_start) 337)
    (= (travel l_start l_l1) 399)
    (= (travel l_start l_l2) 284)
    (= (travel l_start l_l3) 248)
    (= (travel l_start l_l4) 356)
    (= (travel l_start l_l5) 393)
    (= (travel l_start l_l6) 345)
    (= (travel l_start l_l7) 344)
    (= (travel l_start l_l8) 337)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_dish_1) (inhand o_dish_10) (inhand o_dish_11) (inhand o_dish_12) (inhand o_dish_2) (inhand o_dish_3) (inhand o_dish_4) (inhand o_dish_5) (inhand o_dish_6) (inhand o_dish_7) (inhand o_dish_8) (inhand o_dish_9)))
  (:metric minimize (total-cost)))
