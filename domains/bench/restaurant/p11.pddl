; s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: restaurant-o09-2  sha256: a7d07110ca7eb275700f201558f228dcf892cbb65de6ec1a1888667f0749362e
; partition rank: 1  locations: 8  goal objects: 9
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
    o_dish_8 - item
    o_dish_9 - item
  )
  (:init
    (robot-at l_start)
    (at o_dish_1 l_l1)
    (at o_dish_2 l_l1)
    (at o_dish_3 l_l2)
    (at o_dish_4 l_l3)
    (at o_dish_5 l_l4)
    (at o_dish_6 l_l5)
    (at o_dish_7 l_l6)
    (at o_dish_8 l_l7)
    (at o_dish_9 l_l3)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 365)
    (= (travel l_l1 l_l3) 312)
    (= (travel l_l1 l_l4) 399)
    (= (travel l_l1 l_l5) 264)
    (= (travel l_l1 l_l6) 263)
    (= (travel l_l1 l_l7) 285)
    (= (travel l_l1 l_start) 368)
    (= (travel l_l2 l_l1) 365)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 298)
    (= (travel l_l2 l_l4) 239)
    (= (travel l_l2 l_l5) 369)
    (= (travel l_l2 l_l6) 369)
    (= (travel l_l2 l_l7) 395)
    (= (travel l_l2 l_start) 207)
    (= (travel l_l3 l_l1) 312)
    (= (travel l_l3 l_l2) 298)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 335)
    (= (travel l_l3 l_l5) 276)
    (= (travel l_l3 l_l6) 276)
    (= (travel l_l3 l_l7) 303)
    (= (travel l_l3 l_start) 300)
    (= (travel l_l4 l_l1) 399)
    (= (travel l_l4 l_l2) 239)
    (= (travel l_l4 l_l3) 335)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_l5) 400)
    (= (travel l_l4 l_l6) 400)
    (= (travel l_l4 l_l7) 427)
    (= (travel l_l4 l_start) 241)
    (= (travel l_l5 l_l1) 264)
    (= (travel l_l5 l_l2) 369)
    (= (travel l_l5 l_l3) 276)
    (= (travel l_l5 l_l4) 400)
    (= (travel l_l5 l_l5) 200)
    (= (travel l_l5 l_l6) 203)
    (= (travel l_l5 l_l7) 245)
    (= (travel l_l5 l_start) 363)
    (= (travel l_l6 l_l1) 263)
    (= (travel l_l6 l_l2) 369)
    (= (travel l_l6 l_l3) 276)
    (= (travel l_l6 l_l4) 400)
    (= (travel l_l6 l_l5) 203)
    (= (travel l_l6 l_l6) 200)
    (= (travel l_l6 l_l7) 243)
    (= (travel l_l6 l_start) 363)
    (= (travel l_l7 l_l1) 285)
    (= (travel l_l7 l_l2) 395)
    (= (travel l_l7 l_l3) 303)
    (= (travel l_l7 l_l4) 427)
    (= (travel l_l7 l_l5) 245)
    (= (travel l_l7 l_l6) 243)
    (= (travel l_l7 l_l7) 200)
    (= (travel l_l7 l_start) 389)
    (= (travel l_start l_l1) 368)
    (= (travel l_start l_l2) 207)
    (= (travel l_start l_l3) 300)
    (= (travel l_start l_l4) 241)
    (= (travel l_start l_l5) 363)
    (= (travel l_start l_l6) 363)
    (= (travel l_start l_l7) 389)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_dish_1) (inhand o_dish_2) (inhand o_dish_3) (inhand o_dish_4) (inhand o_dish_5) (inhand o_dish_6) (inhand o_dish_7) (inhand o_dish_8) (inhand o_dish_9)))
  (:metric minimize (total-cost)))
