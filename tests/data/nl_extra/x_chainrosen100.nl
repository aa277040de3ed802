g3 1 1 0	# problem unknown
 100 0 1 0 0 	# vars, constraints, objectives, ranges, eqns
 0 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 0 100 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 0 100 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
O0 0
o54
198
o2
n100
o5
o0
v1
o16
o5
v0
n2
n2
o5
o0
o2
n-1
v0
n1
n2
o2
n100
o5
o0
v2
o16
o5
v1
n2
n2
o5
o0
o2
n-1
v1
n1
n2
o2
n100
o5
o0
v3
o16
o5
v2
n2
n2
o5
o0
o2
n-1
v2
n1
n2
o2
n100
o5
o0
v4
o16
o5
v3
n2
n2
o5
o0
o2
n-1
v3
n1
n2
o2
n100
o5
o0
v5
o16
o5
v4
n2
n2
o5
o0
o2
n-1
v4
n1
n2
o2
n100
o5
o0
v6
o16
o5
v5
n2
n2
o5
o0
o2
n-1
v5
n1
n2
o2
n100
o5
o0
v7
o16
o5
v6
n2
n2
o5
o0
o2
n-1
v6
n1
n2
o2
n100
o5
o0
v8
o16
o5
v7
n2
n2
o5
o0
o2
n-1
v7
n1
n2
o2
n100
o5
o0
v9
o16
o5
v8
n2
n2
o5
o0
o2
n-1
v8
n1
n2
o2
n100
o5
o0
v10
o16
o5
v9
n2
n2
o5
o0
o2
n-1
v9
n1
n2
o2
n100
o5
o0
v11
o16
o5
v10
n2
n2
o5
o0
o2
n-1
v10
n1
n2
o2
n100
o5
o0
v12
o16
o5
v11
n2
n2
o5
o0
o2
n-1
v11
n1
n2
o2
n100
o5
o0
v13
o16
o5
v12
n2
n2
o5
o0
o2
n-1
v12
n1
n2
o2
n100
o5
o0
v14
o16
o5
v13
n2
n2
o5
o0
o2
n-1
v13
n1
n2
o2
n100
o5
o0
v15
o16
o5
v14
n2
n2
o5
o0
o2
n-1
v14
n1
n2
o2
n100
o5
o0
v16
o16
o5
v15
n2
n2
o5
o0
o2
n-1
v15
n1
n2
o2
n100
o5
o0
v17
o16
o5
v16
n2
n2
o5
o0
o2
n-1
v16
n1
n2
o2
n100
o5
o0
v18
o16
o5
v17
n2
n2
o5
o0
o2
n-1
v17
n1
n2
o2
n100
o5
o0
v19
o16
o5
v18
n2
n2
o5
o0
o2
n-1
v18
n1
n2
o2
n100
o5
o0
v20
o16
o5
v19
n2
n2
o5
o0
o2
n-1
v19
n1
n2
o2
n100
o5
o0
v21
o16
o5
v20
n2
n2
o5
o0
o2
n-1
v20
n1
n2
o2
n100
o5
o0
v22
o16
o5
v21
n2
n2
o5
o0
o2
n-1
v21
n1
n2
o2
n100
o5
o0
v23
o16
o5
v22
n2
n2
o5
o0
o2
n-1
v22
n1
n2
o2
n100
o5
o0
v24
o16
o5
v23
n2
n2
o5
o0
o2
n-1
v23
n1
n2
o2
n100
o5
o0
v25
o16
o5
v24
n2
n2
o5
o0
o2
n-1
v24
n1
n2
o2
n100
o5
o0
v26
o16
o5
v25
n2
n2
o5
o0
o2
n-1
v25
n1
n2
o2
n100
o5
o0
v27
o16
o5
v26
n2
n2
o5
o0
o2
n-1
v26
n1
n2
o2
n100
o5
o0
v28
o16
o5
v27
n2
n2
o5
o0
o2
n-1
v27
n1
n2
o2
n100
o5
o0
v29
o16
o5
v28
n2
n2
o5
o0
o2
n-1
v28
n1
n2
o2
n100
o5
o0
v30
o16
o5
v29
n2
n2
o5
o0
o2
n-1
v29
n1
n2
o2
n100
o5
o0
v31
o16
o5
v30
n2
n2
o5
o0
o2
n-1
v30
n1
n2
o2
n100
o5
o0
v32
o16
o5
v31
n2
n2
o5
o0
o2
n-1
v31
n1
n2
o2
n100
o5
o0
v33
o16
o5
v32
n2
n2
o5
o0
o2
n-1
v32
n1
n2
o2
n100
o5
o0
v34
o16
o5
v33
n2
n2
o5
o0
o2
n-1
v33
n1
n2
o2
n100
o5
o0
v35
o16
o5
v34
n2
n2
o5
o0
o2
n-1
v34
n1
n2
o2
n100
o5
o0
v36
o16
o5
v35
n2
n2
o5
o0
o2
n-1
v35
n1
n2
o2
n100
o5
o0
v37
o16
o5
v36
n2
n2
o5
o0
o2
n-1
v36
n1
n2
o2
n100
o5
o0
v38
o16
o5
v37
n2
n2
o5
o0
o2
n-1
v37
n1
n2
o2
n100
o5
o0
v39
o16
o5
v38
n2
n2
o5
o0
o2
n-1
v38
n1
n2
o2
n100
o5
o0
v40
o16
o5
v39
n2
n2
o5
o0
o2
n-1
v39
n1
n2
o2
n100
o5
o0
v41
o16
o5
v40
n2
n2
o5
o0
o2
n-1
v40
n1
n2
o2
n100
o5
o0
v42
o16
o5
v41
n2
n2
o5
o0
o2
n-1
v41
n1
n2
o2
n100
o5
o0
v43
o16
o5
v42
n2
n2
o5
o0
o2
n-1
v42
n1
n2
o2
n100
o5
o0
v44
o16
o5
v43
n2
n2
o5
o0
o2
n-1
v43
n1
n2
o2
n100
o5
o0
v45
o16
o5
v44
n2
n2
o5
o0
o2
n-1
v44
n1
n2
o2
n100
o5
o0
v46
o16
o5
v45
n2
n2
o5
o0
o2
n-1
v45
n1
n2
o2
n100
o5
o0
v47
o16
o5
v46
n2
n2
o5
o0
o2
n-1
v46
n1
n2
o2
n100
o5
o0
v48
o16
o5
v47
n2
n2
o5
o0
o2
n-1
v47
n1
n2
o2
n100
o5
o0
v49
o16
o5
v48
n2
n2
o5
o0
o2
n-1
v48
n1
n2
o2
n100
o5
o0
v50
o16
o5
v49
n2
n2
o5
o0
o2
n-1
v49
n1
n2
o2
n100
o5
o0
v51
o16
o5
v50
n2
n2
o5
o0
o2
n-1
v50
n1
n2
o2
n100
o5
o0
v52
o16
o5
v51
n2
n2
o5
o0
o2
n-1
v51
n1
n2
o2
n100
o5
o0
v53
o16
o5
v52
n2
n2
o5
o0
o2
n-1
v52
n1
n2
o2
n100
o5
o0
v54
o16
o5
v53
n2
n2
o5
o0
o2
n-1
v53
n1
n2
o2
n100
o5
o0
v55
o16
o5
v54
n2
n2
o5
o0
o2
n-1
v54
n1
n2
o2
n100
o5
o0
v56
o16
o5
v55
n2
n2
o5
o0
o2
n-1
v55
n1
n2
o2
n100
o5
o0
v57
o16
o5
v56
n2
n2
o5
o0
o2
n-1
v56
n1
n2
o2
n100
o5
o0
v58
o16
o5
v57
n2
n2
o5
o0
o2
n-1
v57
n1
n2
o2
n100
o5
o0
v59
o16
o5
v58
n2
n2
o5
o0
o2
n-1
v58
n1
n2
o2
n100
o5
o0
v60
o16
o5
v59
n2
n2
o5
o0
o2
n-1
v59
n1
n2
o2
n100
o5
o0
v61
o16
o5
v60
n2
n2
o5
o0
o2
n-1
v60
n1
n2
o2
n100
o5
o0
v62
o16
o5
v61
n2
n2
o5
o0
o2
n-1
v61
n1
n2
o2
n100
o5
o0
v63
o16
o5
v62
n2
n2
o5
o0
o2
n-1
v62
n1
n2
o2
n100
o5
o0
v64
o16
o5
v63
n2
n2
o5
o0
o2
n-1
v63
n1
n2
o2
n100
o5
o0
v65
o16
o5
v64
n2
n2
o5
o0
o2
n-1
v64
n1
n2
o2
n100
o5
o0
v66
o16
o5
v65
n2
n2
o5
o0
o2
n-1
v65
n1
n2
o2
n100
o5
o0
v67
o16
o5
v66
n2
n2
o5
o0
o2
n-1
v66
n1
n2
o2
n100
o5
o0
v68
o16
o5
v67
n2
n2
o5
o0
o2
n-1
v67
n1
n2
o2
n100
o5
o0
v69
o16
o5
v68
n2
n2
o5
o0
o2
n-1
v68
n1
n2
o2
n100
o5
o0
v70
o16
o5
v69
n2
n2
o5
o0
o2
n-1
v69
n1
n2
o2
n100
o5
o0
v71
o16
o5
v70
n2
n2
o5
o0
o2
n-1
v70
n1
n2
o2
n100
o5
o0
v72
o16
o5
v71
n2
n2
o5
o0
o2
n-1
v71
n1
n2
o2
n100
o5
o0
v73
o16
o5
v72
n2
n2
o5
o0
o2
n-1
v72
n1
n2
o2
n100
o5
o0
v74
o16
o5
v73
n2
n2
o5
o0
o2
n-1
v73
n1
n2
o2
n100
o5
o0
v75
o16
o5
v74
n2
n2
o5
o0
o2
n-1
v74
n1
n2
o2
n100
o5
o0
v76
o16
o5
v75
n2
n2
o5
o0
o2
n-1
v75
n1
n2
o2
n100
o5
o0
v77
o16
o5
v76
n2
n2
o5
o0
o2
n-1
v76
n1
n2
o2
n100
o5
o0
v78
o16
o5
v77
n2
n2
o5
o0
o2
n-1
v77
n1
n2
o2
n100
o5
o0
v79
o16
o5
v78
n2
n2
o5
o0
o2
n-1
v78
n1
n2
o2
n100
o5
o0
v80
o16
o5
v79
n2
n2
o5
o0
o2
n-1
v79
n1
n2
o2
n100
o5
o0
v81
o16
o5
v80
n2
n2
o5
o0
o2
n-1
v80
n1
n2
o2
n100
o5
o0
v82
o16
o5
v81
n2
n2
o5
o0
o2
n-1
v81
n1
n2
o2
n100
o5
o0
v83
o16
o5
v82
n2
n2
o5
o0
o2
n-1
v82
n1
n2
o2
n100
o5
o0
v84
o16
o5
v83
n2
n2
o5
o0
o2
n-1
v83
n1
n2
o2
n100
o5
o0
v85
o16
o5
v84
n2
n2
o5
o0
o2
n-1
v84
n1
n2
o2
n100
o5
o0
v86
o16
o5
v85
n2
n2
o5
o0
o2
n-1
v85
n1
n2
o2
n100
o5
o0
v87
o16
o5
v86
n2
n2
o5
o0
o2
n-1
v86
n1
n2
o2
n100
o5
o0
v88
o16
o5
v87
n2
n2
o5
o0
o2
n-1
v87
n1
n2
o2
n100
o5
o0
v89
o16
o5
v88
n2
n2
o5
o0
o2
n-1
v88
n1
n2
o2
n100
o5
o0
v90
o16
o5
v89
n2
n2
o5
o0
o2
n-1
v89
n1
n2
o2
n100
o5
o0
v91
o16
o5
v90
n2
n2
o5
o0
o2
n-1
v90
n1
n2
o2
n100
o5
o0
v92
o16
o5
v91
n2
n2
o5
o0
o2
n-1
v91
n1
n2
o2
n100
o5
o0
v93
o16
o5
v92
n2
n2
o5
o0
o2
n-1
v92
n1
n2
o2
n100
o5
o0
v94
o16
o5
v93
n2
n2
o5
o0
o2
n-1
v93
n1
n2
o2
n100
o5
o0
v95
o16
o5
v94
n2
n2
o5
o0
o2
n-1
v94
n1
n2
o2
n100
o5
o0
v96
o16
o5
v95
n2
n2
o5
o0
o2
n-1
v95
n1
n2
o2
n100
o5
o0
v97
o16
o5
v96
n2
n2
o5
o0
o2
n-1
v96
n1
n2
o2
n100
o5
o0
v98
o16
o5
v97
n2
n2
o5
o0
o2
n-1
v97
n1
n2
o2
n100
o5
o0
v99
o16
o5
v98
n2
n2
o5
o0
o2
n-1
v98
n1
n2
x100
0 -1.2
1 1.0
2 -1.2
3 1.0
4 -1.2
5 1.0
6 -1.2
7 1.0
8 -1.2
9 1.0
10 -1.2
11 1.0
12 -1.2
13 1.0
14 -1.2
15 1.0
16 -1.2
17 1.0
18 -1.2
19 1.0
20 -1.2
21 1.0
22 -1.2
23 1.0
24 -1.2
25 1.0
26 -1.2
27 1.0
28 -1.2
29 1.0
30 -1.2
31 1.0
32 -1.2
33 1.0
34 -1.2
35 1.0
36 -1.2
37 1.0
38 -1.2
39 1.0
40 -1.2
41 1.0
42 -1.2
43 1.0
44 -1.2
45 1.0
46 -1.2
47 1.0
48 -1.2
49 1.0
50 -1.2
51 1.0
52 -1.2
53 1.0
54 -1.2
55 1.0
56 -1.2
57 1.0
58 -1.2
59 1.0
60 -1.2
61 1.0
62 -1.2
63 1.0
64 -1.2
65 1.0
66 -1.2
67 1.0
68 -1.2
69 1.0
70 -1.2
71 1.0
72 -1.2
73 1.0
74 -1.2
75 1.0
76 -1.2
77 1.0
78 -1.2
79 1.0
80 -1.2
81 1.0
82 -1.2
83 1.0
84 -1.2
85 1.0
86 -1.2
87 1.0
88 -1.2
89 1.0
90 -1.2
91 1.0
92 -1.2
93 1.0
94 -1.2
95 1.0
96 -1.2
97 1.0
98 -1.2
99 1.0
r
b
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
k99
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
G0 100
0 0
1 0
2 0
3 0
4 0
5 0
6 0
7 0
8 0
9 0
10 0
11 0
12 0
13 0
14 0
15 0
16 0
17 0
18 0
19 0
20 0
21 0
22 0
23 0
24 0
25 0
26 0
27 0
28 0
29 0
30 0
31 0
32 0
33 0
34 0
35 0
36 0
37 0
38 0
39 0
40 0
41 0
42 0
43 0
44 0
45 0
46 0
47 0
48 0
49 0
50 0
51 0
52 0
53 0
54 0
55 0
56 0
57 0
58 0
59 0
60 0
61 0
62 0
63 0
64 0
65 0
66 0
67 0
68 0
69 0
70 0
71 0
72 0
73 0
74 0
75 0
76 0
77 0
78 0
79 0
80 0
81 0
82 0
83 0
84 0
85 0
86 0
87 0
88 0
89 0
90 0
91 0
92 0
93 0
94 0
95 0
96 0
97 0
98 0
99 0
