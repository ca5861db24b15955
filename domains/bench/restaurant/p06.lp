% s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: restaurant-o05-3  sha256: 1dfa9b084152db01060005d7f677da6c0469905fcf1ff086e952873405ab66c1
% partition rank: 1  locations: 6  goal objects: 5
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_dish_1,l_l1).
at(o_dish_2,l_l2).
at(o_dish_3,l_l3).
at(o_dish_4,l_l4).
at(o_dish_5,l_l5).
bound(1308).
end_regret(l_l1,0).
end_regret(l_l2,0).
end_regret(l_l3,0).
end_regret(l_l4,25).
end_regret(l_l5,0).
end_regret(l_start,27).
leg(l_l1,l_l2,250).
leg(l_l1,l_l3,408).
leg(l_l1,l_l4,328).
leg(l_l1,l_l5,310).
leg(l_l2,l_l1,250).
leg(l_l2,l_l3,426).
leg(l_l2,l_l4,338).
leg(l_l2,l_l5,288).
leg(l_l3,l_l1,408).
leg(l_l3,l_l2,426).
leg(l_l3,l_l4,294).
leg(l_l3,l_l5,351).
leg(l_l4,l_l1,328).
leg(l_l4,l_l2,338).
leg(l_l4,l_l3,294).
leg(l_l4,l_l5,258).
leg(l_l5,l_l1,310).
leg(l_l5,l_l2,288).
leg(l_l5,l_l3,351).
leg(l_l5,l_l4,258).
leg(l_start,l_l1,315).
leg(l_start,l_l2,344).
leg(l_start,l_l3,292).
leg(l_start,l_l4,231).
leg(l_start,l_l5,275).
regret(l_l1,l_l2,0).
regret(l_l1,l_l3,89).
regret(l_l1,l_l4,70).
regret(l_l1,l_l5,27).
regret(l_l2,l_l1,0).
regret(l_l2,l_l3,107).
regret(l_l2,l_l4,80).
regret(l_l2,l_l5,5).
regret(l_l3,l_l1,158).
regret(l_l3,l_l2,176).
regret(l_l3,l_l4,36).
regret(l_l3,l_l5,68).
regret(l_l4,l_l1,103).
regret(l_l4,l_l2,113).
regret(l_l4,l_l3,0).
regret(l_l4,l_l5,0).
regret(l_l5,l_l1,60).
regret(l_l5,l_l2,38).
regret(l_l5,l_l3,32).
regret(l_l5,l_l4,0).
regret(l_start,l_l1,92).
regret(l_start,l_l2,121).
regret(l_start,l_l3,0).
regret(l_start,l_l4,0).
regret(l_start,l_l5,19).
