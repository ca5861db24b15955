; s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: restaurant-o05-2  sha256: 080efa22f51d84dc0de7e2453b0e0fe517a8298a2f3b00d1ffb4af94a10db56f
; partition rank: 1  locations: 5  goal objects: 4
; costs: integer tenths of a second; pickup cost 50
; parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
(define (problem s3o_restaurant-k1)
  (:domain s3o_restaurant)
  (:objects
    l_l1 - location
    l_l2 - location
    l_l3 - location
    l_l4 - location
    l_start - location
    o_dish_1 - item
    o_dish_3 - item
    o_dish_4 - item
    o_dish_5 - item
  )
  (:init
    (robot-at l_start)
    (at o_dish_1 l_l1)
    (at o_dish_3 l_l2)
    (at o_dish_4 l_l3)
    (at o_dish_5 l_l4)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 274)
    (= (travel l_l1 l_l3) 307)
    (= (travel l_l1 l_l4) 359)
    (= (travel l_l1 l_start) 360)
    (= (travel l_l2 l_l1) 274)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 272)
    (= (travel l_l2 l_l4) 339)
    (= (travel l_l2 l_start) 296)
    (= (travel l_l3 l_l1) 307)
    (= (travel l_l3 l_l2) 272)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 274)
    (= (travel l_l3 l_start) 301)
    (= (travel l_l4 l_l1) 359)
    (= (travel l_l4 l_l2) 339)
    (= (travel l_l4 l_l3) 274)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_start) 337)
    (= (travel l_start l_l1) 360)
    (= (travel l_start l_l2) 296)
    (= (travel l_start l_l3) 301)
    (= (travel l_start l_l4) 337)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_dish_1) (inhand o_dish_3) (inhand o_dish_4) (inhand o_dish_5)))
  (:metric minimize (total-cost)))
