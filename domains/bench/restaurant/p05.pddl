; s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: restaurant-o05-2  sha256: 080efa22f51d84dc0de7e2453b0e0fe517a8298a2f3b00d1ffb4af94a10db56f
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
    (= (travel l_l1 l_l2) 228)
    (= (travel l_l1 l_l3) 276)
    (= (travel l_l1 l_l4) 323)
    (= (travel l_l1 l_l5) 375)
    (= (travel l_l1 l_start) 353)
    (= (travel l_l2 l_l1) 228)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 295)
    (= (travel l_l2 l_l4) 299)
    (= (travel l_l2 l_l5) 368)
    (= (travel l_l2 l_start) 325)
    (= (travel l_l3 l_l1) 276)
    (= (travel l_l3 l_l2) 295)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 248)
    (= (travel l_l3 l_l5) 308)
    (= (travel l_l3 l_start) 335)
    (= (travel l_l4 l_l1) 323)
    (= (travel l_l4 l_l2) 299)
    (= (travel l_l4 l_l3) 248)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_l5) 274)
    (= (travel l_l4 l_start) 302)
    (= (travel l_l5 l_l1) 375)
    (= (travel l_l5 l_l2) 368)
    (= (travel l_l5 l_l3) 308)
    (= (travel l_l5 l_l4) 274)
    (= (travel l_l5 l_l5) 200)
    (= (travel l_l5 l_start) 337)
    (= (travel l_start l_l1) 353)
    (= (travel l_start l_l2) 325)
    (= (travel l_start l_l3) 335)
    (= (travel l_start l_l4) 302)
    (= (travel l_start l_l5) 337)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_dish_1) (inhand o_dish_2) (inhand o_dish_3) (inhand o_dish_4) (inhand o_dish_5)))
  (:metric minimize (total-cost)))
