% s3o bench generate: family homes, seed 0, sizes 3,5,8,12,16,20,30,40,60, per-size 2
% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: home-o05-2  sha256: cb1a25927337e4fc34cb44aa3cb3d270a132de637cc9ea02bb54994e82b39576
% partition rank: 1  locations: 6  goal objects: 5
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_item_1,l_l1).
at(o_item_2,l_l2).
at(o_item_3,l_l3).
at(o_item_4,l_l4).
at(o_item_5,l_l5).
bound(1386).
end_regret(l_l1,0).
end_regret(l_l2,44).
end_regret(l_l3,14).
end_regret(l_l4,36).
end_regret(l_l5,0).
end_regret(l_start,46).
leg(l_l1,l_l2,298).
leg(l_l1,l_l3,328).
leg(l_l1,l_l4,306).
leg(l_l1,l_l5,345).
leg(l_l2,l_l1,298).
leg(l_l2,l_l3,284).
leg(l_l2,l_l4,405).
leg(l_l2,l_l5,443).
leg(l_l3,l_l1,328).
leg(l_l3,l_l2,284).
leg(l_l3,l_l4,434).
leg(l_l3,l_l5,473).
leg(l_l4,l_l1,306).
leg(l_l4,l_l2,405).
leg(l_l4,l_l3,434).
leg(l_l4,l_l5,265).
leg(l_l5,l_l1,345).
leg(l_l5,l_l2,443).
leg(l_l5,l_l3,473).
leg(l_l5,l_l4,265).
leg(l_start,l_l1,296).
leg(l_start,l_l2,394).
leg(l_start,l_l3,424).
leg(l_start,l_l4,211).
leg(l_start,l_l5,265).
regret(l_l1,l_l2,0).
regret(l_l1,l_l3,0).
regret(l_l1,l_l4,49).
regret(l_l1,l_l5,44).
regret(l_l2,l_l1,0).
regret(l_l2,l_l3,0).
regret(l_l2,l_l4,192).
regret(l_l2,l_l5,186).
regret(l_l3,l_l1,0).
regret(l_l3,l_l2,0).
regret(l_l3,l_l4,191).
regret(l_l3,l_l5,186).
regret(l_l4,l_l1,0).
regret(l_l4,l_l2,143).
regret(l_l4,l_l3,142).
regret(l_l4,l_l5,0).
regret(l_l5,l_l1,3).
regret(l_l5,l_l2,145).
regret(l_l5,l_l3,145).
regret(l_l5,l_l4,8).
regret(l_start,l_l1,0).
regret(l_start,l_l2,142).
regret(l_start,l_l3,142).
regret(l_start,l_l4,0).
regret(l_start,l_l5,10).
