/* no_gl (a refusal): a program with no GL at all; it prints a line and exits 0. */
#include <stdio.h>

int main(void)
{
    printf("no_gl: this program opens no window and makes no GL call\n");
    return 0;
}
