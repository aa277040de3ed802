g3 1 1 0	# problem unknown
 50 49 1 0 49 	# vars, constraints, objectives, ranges, eqns
 49 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 49 50 49 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 98 50 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
o2
n10
o16
o5
v0
n2
C1
o2
n10
o16
o5
v1
n2
C2
o2
n10
o16
o5
v2
n2
C3
o2
n10
o16
o5
v3
n2
C4
o2
n10
o16
o5
v4
n2
C5
o2
n10
o16
o5
v5
n2
C6
o2
n10
o16
o5
v6
n2
C7
o2
n10
o16
o5
v7
n2
C8
o2
n10
o16
o5
v8
n2
C9
o2
n10
o16
o5
v9
n2
C10
o2
n10
o16
o5
v10
n2
C11
o2
n10
o16
o5
v11
n2
C12
o2
n10
o16
o5
v12
n2
C13
o2
n10
o16
o5
v13
n2
C14
o2
n10
o16
o5
v14
n2
C15
o2
n10
o16
o5
v15
n2
C16
o2
n10
o16
o5
v16
n2
C17
o2
n10
o16
o5
v17
n2
C18
o2
n10
o16
o5
v18
n2
C19
o2
n10
o16
o5
v19
n2
C20
o2
n10
o16
o5
v20
n2
C21
o2
n10
o16
o5
v21
n2
C22
o2
n10
o16
o5
v22
n2
C23
o2
n10
o16
o5
v23
n2
C24
o2
n10
o16
o5
v24
n2
C25
o2
n10
o16
o5
v25
n2
C26
o2
n10
o16
o5
v26
n2
C27
o2
n10
o16
o5
v27
n2
C28
o2
n10
o16
o5
v28
n2
C29
o2
n10
o16
o5
v29
n2
C30
o2
n10
o16
o5
v30
n2
C31
o2
n10
o16
o5
v31
n2
C32
o2
n10
o16
o5
v32
n2
C33
o2
n10
o16
o5
v33
n2
C34
o2
n10
o16
o5
v34
n2
C35
o2
n10
o16
o5
v35
n2
C36
o2
n10
o16
o5
v36
n2
C37
o2
n10
o16
o5
v37
n2
C38
o2
n10
o16
o5
v38
n2
C39
o2
n10
o16
o5
v39
n2
C40
o2
n10
o16
o5
v40
n2
C41
o2
n10
o16
o5
v41
n2
C42
o2
n10
o16
o5
v42
n2
C43
o2
n10
o16
o5
v43
n2
C44
o2
n10
o16
o5
v44
n2
C45
o2
n10
o16
o5
v45
n2
C46
o2
n10
o16
o5
v46
n2
C47
o2
n10
o16
o5
v47
n2
C48
o2
n10
o16
o5
v48
n2
O0 0
o54
50
o5
o0
o2
n-1
v0
n1
n2
o5
o0
o2
n-1
v1
n1
n2
o5
o0
o2
n-1
v2
n1
n2
o5
o0
o2
n-1
v3
n1
n2
o5
o0
o2
n-1
v4
n1
n2
o5
o0
o2
n-1
v5
n1
n2
o5
o0
o2
n-1
v6
n1
n2
o5
o0
o2
n-1
v7
n1
n2
o5
o0
o2
n-1
v8
n1
n2
o5
o0
o2
n-1
v9
n1
n2
o5
o0
o2
n-1
v10
n1
n2
o5
o0
o2
n-1
v11
n1
n2
o5
o0
o2
n-1
v12
n1
n2
o5
o0
o2
n-1
v13
n1
n2
o5
o0
o2
n-1
v14
n1
n2
o5
o0
o2
n-1
v15
n1
n2
o5
o0
o2
n-1
v16
n1
n2
o5
o0
o2
n-1
v17
n1
n2
o5
o0
o2
n-1
v18
n1
n2
o5
o0
o2
n-1
v19
n1
n2
o5
o0
o2
n-1
v20
n1
n2
o5
o0
o2
n-1
v21
n1
n2
o5
o0
o2
n-1
v22
n1
n2
o5
o0
o2
n-1
v23
n1
n2
o5
o0
o2
n-1
v24
n1
n2
o5
o0
o2
n-1
v25
n1
n2
o5
o0
o2
n-1
v26
n1
n2
o5
o0
o2
n-1
v27
n1
n2
o5
o0
o2
n-1
v28
n1
n2
o5
o0
o2
n-1
v29
n1
n2
o5
o0
o2
n-1
v30
n1
n2
o5
o0
o2
n-1
v31
n1
n2
o5
o0
o2
n-1
v32
n1
n2
o5
o0
o2
n-1
v33
n1
n2
o5
o0
o2
n-1
v34
n1
n2
o5
o0
o2
n-1
v35
n1
n2
o5
o0
o2
n-1
v36
n1
n2
o5
o0
o2
n-1
v37
n1
n2
o5
o0
o2
n-1
v38
n1
n2
o5
o0
o2
n-1
v39
n1
n2
o5
o0
o2
n-1
v40
n1
n2
o5
o0
o2
n-1
v41
n1
n2
o5
o0
o2
n-1
v42
n1
n2
o5
o0
o2
n-1
v43
n1
n2
o5
o0
o2
n-1
v44
n1
n2
o5
o0
o2
n-1
v45
n1
n2
o5
o0
o2
n-1
v46
n1
n2
o5
o0
o2
n-1
v47
n1
n2
o5
o0
o2
n-1
v48
n1
n2
o5
o0
o2
n-1
v49
n1
n2
x50
0 -1.2
1 1.0
2 1.0
3 1.0
4 1.0
5 1.0
6 1.0
7 1.0
8 1.0
9 1.0
10 1.0
11 1.0
12 1.0
13 1.0
14 1.0
15 1.0
16 1.0
17 1.0
18 1.0
19 1.0
20 1.0
21 1.0
22 1.0
23 1.0
24 1.0
25 1.0
26 1.0
27 1.0
28 1.0
29 1.0
30 1.0
31 1.0
32 1.0
33 1.0
34 1.0
35 1.0
36 1.0
37 1.0
38 1.0
39 1.0
40 1.0
41 1.0
42 1.0
43 1.0
44 1.0
45 1.0
46 1.0
47 1.0
48 1.0
49 1.0
r
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
4 0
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
k49
1
3
5
7
9
11
13
15
17
19
21
23
25
27
29
31
33
35
37
39
41
43
45
47
49
51
53
55
57
59
61
63
65
67
69
71
73
75
77
79
81
83
85
87
89
91
93
95
97
J0 2
0 0
1 10
J1 2
1 0
2 10
J2 2
2 0
3 10
J3 2
3 0
4 10
J4 2
4 0
5 10
J5 2
5 0
6 10
J6 2
6 0
7 10
J7 2
7 0
8 10
J8 2
8 0
9 10
J9 2
9 0
10 10
J10 2
10 0
11 10
J11 2
11 0
12 10
J12 2
12 0
13 10
J13 2
13 0
14 10
J14 2
14 0
15 10
J15 2
15 0
16 10
J16 2
16 0
17 10
J17 2
17 0
18 10
J18 2
18 0
19 10
J19 2
19 0
20 10
J20 2
20 0
21 10
J21 2
21 0
22 10
J22 2
22 0
23 10
J23 2
23 0
24 10
J24 2
24 0
25 10
J25 2
25 0
26 10
J26 2
26 0
27 10
J27 2
27 0
28 10
J28 2
28 0
29 10
J29 2
29 0
30 10
J30 2
30 0
31 10
J31 2
31 0
32 10
J32 2
32 0
33 10
J33 2
33 0
34 10
J34 2
34 0
35 10
J35 2
35 0
36 10
J36 2
36 0
37 10
J37 2
37 0
38 10
J38 2
38 0
39 10
J39 2
39 0
40 10
J40 2
40 0
41 10
J41 2
41 0
42 10
J42 2
42 0
43 10
J43 2
43 0
44 10
J44 2
44 0
45 10
J45 2
45 0
46 10
J46 2
46 0
47 10
J47 2
47 0
48 10
J48 2
48 0
49 10
G0 50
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
