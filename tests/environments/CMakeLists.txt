# Tests of environments/ and of the dynamic-obstacle motion models.
