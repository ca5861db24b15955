% s3o bench generate: family synthetic, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: synthetic-n05-3  sha256: 0000000000000000000000000000000000000000000000000000000000000000
% partition rank: 1  locations: 5  goal objects: 6
% costs: integer tenths of a second; pickup cost 50
% parameters: delta=5.0, gamma=20.0, seed=507, speed=0.4
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_obj01,l_loc01).
at(o_obj02,l_loc02).
at(o_obj03,l_loc03).
at(o_obj04,l_loc04).
at(o_obj05,l_loc03).
at(o_obj06,l_loc04).
bound(1111).
end_regret(l_loc01,0).
end_regret(l_loc02,0).
end_regret(l_loc03,28).
end_regret(l_loc04,16).
end_regret(l_start,5).
leg(l_loc01,l_loc02,376).
leg(l_loc01,l_loc03,281).
leg(l_loc01,l_loc04,293).
leg(l_loc02,l_loc01,376).
leg(l_loc02,l_loc03,340).
leg(l_loc02,l_loc04,405).
leg(l_loc03,l_loc01,281).
leg(l_loc03,l_loc02,340).
leg(l_loc03,l_loc04,265).
leg(l_loc04,l_loc01,293).
leg(l_loc04,l_loc02,405).
leg(l_loc04,l_loc03,265).
leg(l_start,l_loc01,305).
leg(l_start,l_loc02,272).
leg(l_start,l_loc03,276).
leg(l_start,l_loc04,340).
regret(l_loc01,l_loc02,99).
regret(l_loc01,l_loc03,0).
regret(l_loc01,l_loc04,0).
regret(l_loc02,l_loc01,67).
regret(l_loc02,l_loc03,59).
regret(l_loc02,l_loc04,112).
regret(l_loc03,l_loc01,0).
regret(l_loc03,l_loc02,91).
regret(l_loc03,l_loc04,0).
regret(l_loc04,l_loc01,0).
regret(l_loc04,l_loc02,144).
regret(l_loc04,l_loc03,0).
regret(l_start,l_loc01,1).
regret(l_start,l_loc02,0).
regret(l_start,l_loc03,0).
regret(l_start,l_loc04,52).
