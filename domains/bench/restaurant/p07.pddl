; s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: restaurant-o07-1  sha256: a56676ac334999ee04eaf98f1f9129645ee709d6ad3f94f187e18e80ed14e3bd
; partition rank: 1  locations: 8  goal objects: 7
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
    (at o_dish_7 l_l7)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 338)
    (= (travel l_l1 l_l3) 297)
    (= (travel l_l1 l_l4) 335)
    (= (travel l_l1 l_l5) 261)
    (= (travel l_l1 l_l6) 310)
    (= (travel l_l1 l_l7) 325)
    (= (travel l_l1 l_start) 233)
    (= (travel l_l2 l_l1) 338)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 313)
    (= (travel l_l2 l_l4) 420)
    (= (travel l_l2 l_l5) 395)
    (= (travel l_l2 l_l6) 445)
    (= (travel l_l2 l_l7) 395)
    (= (travel l_l2 l_start) 324)
    (= (travel l_l3 l_l1) 297)
    (= (travel l_l3 l_l2) 313)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 314)
    (= (travel l_l3 l_l5) 336)
    (= (travel l_l3 l_l6) 384)
    (= (travel l_l3 l_l7) 289)
    (= (travel l_l3 l_start) 305)
    (= (travel l_l4 l_l1) 335)
    (= (travel l_l4 l_l2) 420)
    (= (travel l_l4 l_l3) 314)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_l5) 326)
    (= (travel l_l4 l_l6) 348)
    (= (travel l_l4 l_l7) 227)
    (= (travel l_l4 l_start) 364)
    (= (travel l_l5 l_l1) 261)
    (= (travel l_l5 l_l2) 395)
    (= (travel l_l5 l_l3) 336)
    (= (travel l_l5 l_l4) 326)
    (= (travel l_l5 l_l5) 200)
    (= (travel l_l5 l_l6) 249)
    (= (travel l_l5 l_l7) 325)
    (= (travel l_l5 l_start) 293)
    (= (travel l_l6 l_l1) 310)
    (= (travel l_l6 l_l2) 445)
    (= (travel l_l6 l_l3) 384)
    (= (travel l_l6 l_l4) 348)
    (= (travel l_l6 l_l5) 249)
    (= (travel l_l6 l_l6) 200)
    (= (travel l_l6 l_l7) 367)
    (= (travel l_l6 l_start) 343)
    (= (travel l_l7 l_l1) 325)
    (= (travel l_l7 l_l2) 395)
    (= (travel l_l7 l_l3) 289)
    (= (travel l_l7 l_l4) 227)
    (= (travel l_l7 l_l5) 325)
    (= (travel l_l7 l_l6) 367)
    (= (travel l_l7 l_l7) 200)
    (= (travel l_l7 l_start) 352)
    (= (travel l_start l_l1) 233)
    (= (travel l_start l_l2) 324)
    (= (travel l_start l_l3) 305)
    (= (travel l_start l_l4) 364)
    (= (travel l_start l_l5) 293)
    (= (travel l_start l_l6) 343)
    (= (travel l_start l_l7) 352)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_dish_1) (inhand o_dish_2) (inhand o_dish_3) (inhand o_dish_4) (inhand o_dish_5) (inhand o_dish_6) (inhand o_dish_7)))
  (:metric minimize (total-cost)))
