#version 330 core
// depth only: the fixed function writes it
void main() {
}
